#pragma once
/// @file replan.hpp
/// Changing the target mid-move: the new plan starts from the running plan's full jet
/// y, y', ..., y'''' at the switch time t_r, so y is C^4 there. The inverse (Eq. (9), (10))
/// depends on y..y'''' only, hence states, torque and voltage are continuous at t_r; the only
/// possible jump is the Coulomb term fc sgn(theta') if theta' changes sign exactly there.
/// The replanned feed-forward keeps the running generator's model: no parameters are passed
/// again, so the arm cannot silently change at the switch.
/// Real-time: one polynomial evaluation and one plan (no allocation, no exceptions, bounded).

#include <cmath>

#include "flatarm/feedforward.hpp"
#include "flatarm/generator.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// The running polynomial up to t_r, the new one from t_r on (the trajectory concept,
/// trajectory.hpp; t_r is its breakpoint when it lies inside the move).
template <class ScalarT>
class ReplannedPolynomial {
 public:
  using Scalar = ScalarT;
  using Flat = Jet<Scalar>;
  using Polynomial = BoundaryPolynomial<Scalar, kJetOrder>;
  using Boundary = typename Polynomial::Boundary;

  /// `running` switched at t_r to reach `to` at t_end (> t_r), checked under `md` as
  /// Generator::plan checks a plan. Works at any t_r: before t1 or after t2 the held boundary
  /// jet is the one continued. On failure *this is unchanged.
  Status build(const Model<Scalar>& md, const Polynomial& running, Scalar t_r, const Boundary& to,
               Scalar t_end) noexcept {
    Jet<Scalar> from{};
    if (running.evaluate(t_r, from) == Phase::InvalidTime) return {Result::NonFiniteTime};
    Polynomial next{};
    const Status st = Generator<Scalar, kJetOrder>::build(md, next, from, to, t_r, t_end);
    if (!st.ok()) return st;
    before_ = running;
    after_ = next;
    return {};
  }

  Phase evaluate(Scalar t, Jet<Scalar>& out) const noexcept {
    if (!std::isfinite(t)) return before_.evaluate(t, out);  // InvalidTime, the start jet
    if (t < after_.t1()) {
      const Phase p = before_.evaluate(t, out);
      return p == Phase::After ? Phase::Moving : p;  // held end jet of the old plan: still moving
    }
    const Phase p = after_.evaluate(t, out);
    // Before the old plan's start only when the switch came after it (else it is the new start).
    return p == Phase::Before ? Phase::Moving : p;
  }

  Scalar t_start() const noexcept { return std::fmin(before_.t1(), after_.t1()); }
  Scalar t_end() const noexcept { return after_.t2(); }
  /// t_r when it lies inside (t_start, t_end).
  int breakpoints(Scalar* out, int capacity) const noexcept {
    if (!(after_.t1() > t_start())) return 0;
    if (capacity > 0) out[0] = after_.t1();
    return 1;
  }

  const Polynomial& before() const noexcept { return before_; }
  const Polynomial& after() const noexcept { return after_; }
  Scalar t_switch() const noexcept { return after_.t1(); }

 private:
  Polynomial before_{};
  Polynomial after_{};
};

/// The replanned feed-forward: the switched trajectory through the running model.
template <class Scalar>
using Replanned = FeedForward<ReplannedPolynomial<Scalar>, Model<Scalar>>;

/// The feed-forward of `running` switched at t_r to reach `to` at t_end, into `out`, with
/// running's model. On failure `out` is unchanged.
template <class Scalar>
Status replan(const Generator<Scalar, kJetOrder>& running, Scalar t_r,
              const BoundaryJet<Scalar, kJetOrder>& to, Scalar t_end, Replanned<Scalar>& out) noexcept {
  ReplannedPolynomial<Scalar> traj{};
  const Status st = traj.build(running.model(), running.polynomial(), t_r, to, t_end);
  if (st.ok()) out = Replanned<Scalar>(traj, running.model());
  return st;
}

/// In place: gen's plan becomes the one from its own jet at t_r to `to` at t_end (> t_r),
/// under gen's model. On failure gen is unchanged. Order 4 only: the jet holds exactly the
/// 4 derivatives matched.
template <class Scalar>
Status replan(Generator<Scalar, kJetOrder>& gen, Scalar t_r, const BoundaryJet<Scalar, kJetOrder>& to,
              Scalar t_end) noexcept {
  Jet<Scalar> from{};
  if (gen.polynomial().evaluate(t_r, from) == Phase::InvalidTime) return {Result::NonFiniteTime};
  return gen.plan(gen.model(), from, to, t_r, t_end);
}

/// Replans to come to rest at y_target at t_end.
template <class Scalar>
Status replan_to_rest(Generator<Scalar, kJetOrder>& gen, Scalar t_r, Scalar y_target, Scalar t_end) noexcept {
  return replan(gen, t_r, at_rest<Scalar, kJetOrder>(y_target), t_end);
}

template <class Scalar>
Status replan_to_rest(const Generator<Scalar, kJetOrder>& running, Scalar t_r, Scalar y_target, Scalar t_end,
                      Replanned<Scalar>& out) noexcept {
  return replan(running, t_r, at_rest<Scalar, kJetOrder>(y_target), t_end, out);
}

}  // namespace flatarm
