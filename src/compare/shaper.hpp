#pragma once
/// @file shaper.hpp
/// ZV and ZVD input shapers: impulse trains that, convolved with a reference, cancel the
/// residual vibration of one second-order mode (Singer & Seering).

#include <vector>

namespace flatarm::compare {

/// One impulse of a shaper: amplitude a at time t (t >= 0).
struct Impulse {
  double t;
  double a;
};

/// Impulses in time order, amplitudes summing to 1 (the shaped move ends where the unshaped does).
struct Shaper {
  std::vector<Impulse> impulses;
  /// The time the shaper adds to a move: its last impulse time.
  double duration() const { return impulses.empty() ? 0.0 : impulses.back().t; }
};

/// The identity shaper: one unit impulse at 0.
Shaper unshaped();

/// K = exp(-zeta pi / sqrt(1 - zeta^2)), Td = 1 / (f sqrt(1 - zeta^2)); f in Hz, 0 <= zeta < 1.
double shaper_K(double zeta);
double damped_period(double f, double zeta);

/// ZV: [1, K] / (1 + K) at [0, Td/2].
Shaper zv(double f, double zeta);

/// ZVD: [1, 2K, K^2] / (1 + K)^2 at [0, Td/2, Td].
Shaper zvd(double f, double zeta);

/// Residual vibration of the mode (omega rad/s, zeta) after the last impulse, relative to the
/// response of a unit impulse at the same time: |sum a_i e^(zeta omega t_i) e^(j omega_d t_i)|
/// e^(-zeta omega t_n). 0 at the design mode, 1 for the unshaped train.
double residual_ratio(const Shaper& s, double omega, double zeta);

}  // namespace flatarm::compare
