#pragma once
/// @file sign_changes.hpp
/// Where the Coulomb term of a feed-forward switches: the times where a motor's rate
/// (Arm::motor_rate, feedforward.hpp) changes sign, for any trajectory and any arm model.
/// Used to give the simulator its breakpoints and to split limit checks; not meant per cycle
/// (thousands of samples), but without allocation or exceptions.

#include <array>

#include "flatarm/feedforward.hpp"

namespace flatarm {

/// Calls on_change(t, j) for every time t in (t_start, t_end) where motor j's rate changes
/// sign, for j = 0 .. kMotors-1, piece by piece between the trajectory's breakpoints.
/// A grid of `grid` cells per piece finds the changes; bisection on the computed sign then
/// places each where the feed-forward's Coulomb term actually switches (t is the first time of
/// the new sign, to adjacent floating-point numbers). Changes closer together than one grid
/// cell are missed. Breakpoints beyond MaxBreakpoints are ignored (their pieces merge).
template <int MaxBreakpoints = 256, class FF, class OnChange>
void for_each_sign_change(const FF& ff, OnChange&& on_change,
                          int grid = 4096) noexcept(noexcept(on_change(typename FF::Scalar{}, 0))) {
  using Scalar = typename FF::Scalar;
  std::array<Scalar, MaxBreakpoints> bp{};
  int n = ff.trajectory().breakpoints(bp.data(), MaxBreakpoints);
  if (n > MaxBreakpoints) n = MaxBreakpoints;
  auto rate = [&ff](Scalar t, int j) noexcept {
    typename FF::SampleType s;
    ff.sample(t, s);
    return ff.arm().motor_rate(s.x, j);
  };
  auto sign = [](Scalar v) noexcept { return (v > Scalar(0)) - (v < Scalar(0)); };
  for (int j = 0; j < FF::ArmType::kMotors; ++j) {
    Scalar a = ff.t_start();
    for (int piece = 0; piece <= n; ++piece) {
      const Scalar b = piece < n ? bp[piece] : ff.t_end();
      Scalar last_t = a;
      int last_sign = 0;
      for (int k = 1; k < grid; ++k) {
        const Scalar t = a + (b - a) * k / grid;
        const int s = sign(rate(t, j));
        if (s == 0) continue;
        if (last_sign != 0 && s != last_sign) {
          Scalar lo = last_t, hi = t;  // sign(lo) == last_sign, sign(hi) != last_sign
          for (int i = 0; i < 200; ++i) {
            const Scalar mid = Scalar(0.5) * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            (sign(rate(mid, j)) == last_sign ? lo : hi) = mid;
          }
          on_change(hi, j);
        }
        last_sign = s;
        last_t = t;
      }
      a = b;
    }
  }
}

}  // namespace flatarm
