#pragma once
/// @file tick_timer.hpp
/// A serialised cycle-counter timestamp for timing one short call, and its conversion to ns.
/// On x86-64 the TSC (invariant on this class of machine) fenced with lfence on both sides, so
/// that the timed instructions can neither start before the first read nor still be in flight
/// at the second; elsewhere steady_clock.

#include <chrono>
#include <cstdint>

#if defined(__x86_64__)
#define FLATARM_BENCH_TSC 1
#endif

namespace flatarm::bench {

inline std::uint64_t ticks() noexcept {
#ifdef FLATARM_BENCH_TSC
  // One asm statement: volatile asm is never reordered against the other volatile asm below.
  std::uint32_t lo, hi;
  asm volatile("lfence\n\trdtsc\n\tlfence" : "=a"(lo), "=d"(hi) : : "memory");
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

/// The name of the time source, for the report.
inline const char* tick_source() noexcept {
#ifdef FLATARM_BENCH_TSC
  return "rdtsc+lfence";
#else
  return "steady_clock";
#endif
}

/// Nanoseconds per tick, measured against steady_clock over about `ms` milliseconds.
inline double ns_per_tick(int ms) noexcept {
#ifdef FLATARM_BENCH_TSC
  using clock = std::chrono::steady_clock;
  const auto c0 = clock::now();
  const std::uint64_t t0 = ticks();
  while (clock::now() - c0 < std::chrono::milliseconds(ms)) {}
  const std::uint64_t t1 = ticks();
  const auto c1 = clock::now();
  return std::chrono::duration<double, std::nano>(c1 - c0).count() / static_cast<double>(t1 - t0);
#else
  (void)ms;
  return 1e9 * std::chrono::steady_clock::period::num / std::chrono::steady_clock::period::den;
#endif
}

/// The step the tick counter advances by (the gcd of many short intervals): 1 on a TSC that
/// counts every cycle; on AMD Zen the TSC moves in steps of P0/100 MHz ticks (21 at 2.1 GHz).
inline double tick_resolution() noexcept {
  std::uint64_t g = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t a = ticks();
    std::uint64_t d = ticks() - a;
    while (d != 0) {
      const std::uint64_t r = g % d;
      g = d;
      d = r;
    }
  }
  return g == 0 ? 1.0 : static_cast<double>(g);
}

/// Makes the compiler treat v as read (and memory as possibly read and written): the work
/// that produced v cannot be dropped or moved past this point.
template <class T>
inline void keep(const T& v) noexcept {
  asm volatile("" : : "r"(&v) : "memory");
}

/// Makes the compiler treat the scalar v as produced here (in a register): the work that
/// consumes it cannot start earlier.
template <class T>
inline void launder(T& v) noexcept {
#ifdef FLATARM_BENCH_TSC
  asm volatile("" : "+x"(v));
#else
  asm volatile("" : "+r"(v));
#endif
}

}  // namespace flatarm::bench
