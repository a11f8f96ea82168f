#pragma once
// Deciding the Coulomb regime at the start, at breakpoints and at CVODE roots (internal).

#include "flatarm/sim/input.hpp"
#include "flatarm/sim/state.hpp"
#include "plant.hpp"

namespace flatarm::sim::detail {

/// The input on one piece [a, b] between breakpoints, evaluated only strictly inside, so that
/// at a or b it yields the one-sided limit of a function that jumps there.
struct PieceInput {
  const Input* input{};
  double a{}, b{};
  double clamp(double t) const noexcept;
  double operator()(double t) const { return input->value(clamp(t)); }
};

/// Mode for state x at time t (on the piece of `u`). A motor with theta' != 0 slips that way.
/// At theta' == 0 it sticks while |net| <= fc and slips toward the net torque otherwise; when
/// |net| is within a tolerance of fc, the sign of the first non-vanishing time derivative of
/// the net torque (motor held, from the right) decides: outward, the motor breaks away at once,
/// however flat the excess starts (t, t^2, t^3, t^5, ...); inward or none, it sticks.
FrictionMode decide(const Plant& plant, const PieceInput& u, double t, const PlantState& x);

}  // namespace flatarm::sim::detail
