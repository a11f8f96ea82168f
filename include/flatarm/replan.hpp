#pragma once
/// @file replan.hpp
/// Changing the target mid-move: the new plan starts from the running plan's full jet
/// y, y', ..., y'''' at the switch time t_r, so y is C^4 there. The inverse (Eq. (9), (10))
/// depends on y..y'''' only, hence states, torque and voltage are continuous at t_r; the only
/// possible jump is the Coulomb term fc sgn(theta') if theta' changes sign exactly there.
/// Real-time: one polynomial evaluation and one plan (no allocation, no exceptions, bounded).

#include "flatarm/generator.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// Replaces gen's plan by one from its own jet at t_r to `to` at t_end (> t_r).
/// Works at any t_r: before t1 or after t2 the held boundary jet is the one continued.
/// On failure gen is unchanged. Order 4 only: the jet holds exactly the 4 derivatives matched.
template <class Scalar>
Status replan(Generator<Scalar, kJetOrder>& gen, const Parameters<Scalar>& params, Scalar t_r,
              const BoundaryJet<Scalar, kJetOrder>& to, Scalar t_end) noexcept {
  Jet<Scalar> from{};
  if (gen.polynomial().evaluate(t_r, from) == Phase::InvalidTime) return {Result::NonFiniteTime, {}};
  return gen.plan(params, from, to, t_r, t_end);
}

/// Replans to come to rest at y_target at t_end.
template <class Scalar>
Status replan_to_rest(Generator<Scalar, kJetOrder>& gen, const Parameters<Scalar>& params, Scalar t_r,
                      Scalar y_target, Scalar t_end) noexcept {
  return replan(gen, params, t_r, at_rest<Scalar, kJetOrder>(y_target), t_end);
}

}  // namespace flatarm
