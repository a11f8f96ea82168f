#pragma once
// Helpers shared by the simulator tests.

#include <cmath>

#include "flatarm/generator.hpp"
#include "flatarm/sim/sim.hpp"

namespace flatarm::sim::test {

/// The plan's state at t (the plant starts there for a feed-forward run).
inline PlantState planned_state(const Generatord& g, double t) {
  Sample<double> s;
  g.sample(t, s);
  return {s.x.theta, s.x.theta_dot, s.x.alpha, s.x.alpha_dot};
}

/// Largest |y - y*| over the samples.
inline double max_tracking_error(const Generatord& g, const Simulation& r) {
  double worst = 0;
  Sample<double> s;
  for (const SimSample& q : r.samples) {
    g.sample(q.t, s);
    worst = std::fmax(worst, std::fabs(q.x.theta + q.x.alpha - s.y[0]));
  }
  return worst;
}

}  // namespace flatarm::sim::test
