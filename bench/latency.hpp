#pragma once
/// @file latency.hpp
/// Times each call on its own: one serialised timestamp pair per call, the pair's own cost
/// (measured on an empty call in the same way) subtracted.

#include <cstdint>
#include <vector>

#include "distribution.hpp"
#include "tick_timer.hpp"

namespace flatarm::bench {

/// The time base: ns per tick, the tick step, and the empty-call cost in ticks.
struct TimeBase {
  double ns_per_tick{1};
  double resolution{1};
  double overhead{0};
};

/// Ticks of each call(arg) for arg in args, in order, `passes` times over args. The argument
/// is laundered after the first timestamp so that no work on it can start before it.
template <class Arg, class Call>
std::vector<double> ticks_each(const std::vector<Arg>& args, int passes, Call&& call) {
  std::vector<double> out;
  out.reserve(args.size() * static_cast<std::size_t>(passes));
  for (int p = 0; p < passes; ++p) {
    for (const Arg& a : args) {
      Arg x = a;
      const std::uint64_t t0 = ticks();
      launder(x);
      call(x);
      const std::uint64_t t1 = ticks();
      out.push_back(static_cast<double>(t1 - t0));
    }
  }
  return out;
}

/// Calibrates the time base; the overhead is the (dequantised) median of an empty timed call.
template <class Arg>
TimeBase time_base(const std::vector<Arg>& args, int calibrate_ms) {
  TimeBase tb;
  tb.ns_per_tick = ns_per_tick(calibrate_ms);
  tb.resolution = tick_resolution();
  std::vector<double> t = ticks_each(args, 1, [](const Arg& a) { keep(a); });
  tb.overhead = summarise(t, tb.resolution).median;
  return tb;
}

/// Per-call latency in ns (timer overhead subtracted), summarised. A warm-up pass runs first.
template <class Arg, class Call>
Distribution latency_ns(const std::vector<Arg>& args, int passes, const TimeBase& tb, Call&& call) {
  (void)ticks_each(args, 1, call);  // warm caches and branch predictors
  std::vector<double> t = ticks_each(args, passes, call);
  Distribution d = summarise(t, tb.resolution);
  for (double* v : {&d.min, &d.median, &d.p99, &d.p999, &d.max}) *v = (*v - tb.overhead) * tb.ns_per_tick;
  return d;
}

}  // namespace flatarm::bench
