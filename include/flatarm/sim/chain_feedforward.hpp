#pragma once
/// @file chain_feedforward.hpp
/// The chain generator's feed-forward as the chain plant's input, and the plan's reference.

#include <Eigen/Geometry>  // cross(), used by chain/model.hpp (which does not include it itself)
#include <functional>
#include <vector>

#include "flatarm/chain/description.hpp"
#include "flatarm/chain/generator.hpp"
#include "flatarm/sim/chain.hpp"

namespace flatarm::sim {

/// Times in (t1, t2) where f changes sign (a fine grid, then bisection to adjacent doubles).
std::vector<double> sign_changes(const std::function<double(double)>& f, double t1, double t2);

/// The generator's feed-forward voltage (kind Voltage) or torque (kind Torque) on every joint.
/// Breakpoints: t1, t2 and every time inside the move where some joint's planned theta'
/// changes sign (there its Coulomb term jumps by 2 fc). The generator is copied.
template <int N, int Order>
ChainInput chain_feedforward_input(const chain::ChainGenerator<double, N, Order>& g,
                                   InputKind kind = InputKind::Voltage) {
  ChainInput in;
  in.kinds.assign(N, kind);
  in.value = [g, kind](double t, double* out) {
    chain::ChainSample<double, N> s{};
    g.sample(t, s);
    for (int j = 0; j < N; ++j)
      out[j] = kind == InputKind::Voltage ? s.x.joints[j].voltage : s.x.joints[j].torque;
  };
  const double t1 = g.polynomial().t_start(), t2 = g.polynomial().t_end();
  in.breakpoints = {t1, t2};
  for (int j = 0; j < N; ++j) {
    const std::vector<double> b = sign_changes(
        [&g, j](double t) {
          chain::ChainSample<double, N> s{};
          g.sample(t, s);
          return s.x.joints[j].theta_dot;
        },
        t1, t2);
    in.breakpoints.insert(in.breakpoints.end(), b.begin(), b.end());
  }
  return in;
}

/// The plan's state at t, per joint (the plant starts there for a feed-forward run).
template <int N, int Order>
std::vector<PlantState> planned_states(const chain::ChainGenerator<double, N, Order>& g, double t) {
  chain::ChainSample<double, N> s{};
  g.sample(t, s);
  std::vector<PlantState> x(N);
  for (int j = 0; j < N; ++j) {
    const auto& m = s.x.joints[j];
    x[static_cast<std::size_t>(j)] = {m.theta, m.theta_dot, m.alpha, m.alpha_dot};
  }
  return x;
}

}  // namespace flatarm::sim
