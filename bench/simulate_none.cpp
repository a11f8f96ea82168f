// Built when the simulator library is not part of the build (FLATARM_BUILD_CLI=OFF or no src/sim).
#include "simulate.hpp"

flatarm::bench::SimulateResult flatarm::bench::simulate_paper(int) {
  SimulateResult r;
  r.why = "flatarm_bench was built without the simulator library (src/sim)";
  return r;
}
