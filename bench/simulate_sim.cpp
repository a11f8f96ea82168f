// The paper's move (0 -> 0.06 rad in 1 s, Table 1) driven by its feed-forward voltage, plus a
// 1 s hold, on the CVODE plant with the simulator's default options (stick-slip friction,
// rtol 1e-10), reporting only the end state: the cost of the integration itself.
#include <chrono>

#include "flatarm/generator.hpp"
#include "flatarm/sim/sim.hpp"
#include "simulate.hpp"

flatarm::bench::SimulateResult flatarm::bench::simulate_paper(int reps) {
  SimulateResult r;
  Generatord gen;
  if (!gen.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok()) {
    r.why = "planning the paper's move failed";
    return r;
  }
  const sim::Input input = sim::feedforward_input(gen);
  for (int i = 0; i < reps; ++i) {
    const auto a = std::chrono::steady_clock::now();
    const sim::Simulation s = sim::simulate(Parameters<double>::table1(), input, sim::PlantState{}, 0.0, 2.0);
    const auto b = std::chrono::steady_clock::now();
    if (!s.ok()) {
      r.available = false;
      r.why = "simulation failed: " + s.error->message;
      return r;
    }
    const double ms = std::chrono::duration<double, std::milli>(b - a).count();
    if (!r.available || ms < r.ms) {
      r.ms = ms;
      r.steps = s.stats.steps;
    }
    r.available = true;
  }
  return r;
}
