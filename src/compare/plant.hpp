#pragma once
/// @file plant.hpp
/// Runs one strategy on the reference plant (flatarm::sim, CVODE with stick-slip friction).

#include "flatarm/parameters.hpp"
#include "metrics.hpp"
#include "strategy.hpp"

namespace flatarm::compare {

struct RunOptions {
  double dt = 1e-3;     ///< output grid and, for closed-loop strategies, the control period
  double window = 2.0;  ///< residual window after the commanded motion [s]
};

/// Simulates the plant (its own parameters: the mismatch) from rest at the move's start,
/// driven by the strategy, from t = 0 to t_end, sampled every opt.dt. Open-loop strategies
/// give the plant V(t) directly; the closed loop is a sampled controller (zero-order hold at
/// opt.dt, as firmware runs it). Throws std::runtime_error on a solver failure.
Trace simulate(const Strategy& s, const Parameters<double>& plant, double y1, double t_end,
               const RunOptions& opt);

}  // namespace flatarm::compare
