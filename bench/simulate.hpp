#pragma once
/// @file simulate.hpp
/// Cost of simulating the paper's move plus a 1 s hold on the CVODE plant (src/sim).

#include <string>

namespace flatarm::bench {

struct SimulateResult {
  bool available{false};
  double ms{0};     ///< wall time of the best run
  long steps{0};    ///< integrator steps of that run
  std::string why;  ///< when not available
};

/// Best of `reps` runs; not available when the bench was built without the simulator.
SimulateResult simulate_paper(int reps);

}  // namespace flatarm::bench
