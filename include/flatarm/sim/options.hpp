#pragma once
/// @file options.hpp
/// Solver settings and output times of a simulation.

#include <vector>

namespace flatarm::sim {

enum class Method {
  Adams,  ///< variable order 1-12; fastest at the tight default tolerances (the plant is mildly stiff)
  Bdf,    ///< variable order 1-5; for stiff plant parameters
};

struct Options {
  double rtol{1e-10};        ///< relative tolerance
  double atol{1e-12};        ///< absolute tolerance on every state
  long max_steps{500000};    ///< total CVODE steps over the whole run
  int max_switches{100000};  ///< total stick/slip mode switches
  double max_step{0};        ///< largest step [s]; 0: no limit
  Method method{Method::Adams};
  /// 0: stick-slip Coulomb friction (the reference model). > 0: the common smoothed
  /// substitute F_c = fc tanh(theta'/v) with this v [rad/s], no sticking and no switching
  /// (to show what such models predict, e.g. the slow creep of the paper's Fig. 6).
  double tanh_velocity{0};
  /// Where to report the state: ascending, inside [t0, t_end]. Empty: t0 and t_end.
  std::vector<double> output_times;
};

/// t0, t0 + 1/rate, ..., up to t_end (t_end included when it falls on the grid within 1e-9/rate).
std::vector<double> sample_times(double t0, double t_end, double rate);

}  // namespace flatarm::sim
