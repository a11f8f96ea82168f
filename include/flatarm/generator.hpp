#pragma once
/// @file generator.hpp
/// Plan + inverse: the single-link feed-forward generator called once per control cycle, the
/// pair (boundary polynomial, single-link model) of feedforward.hpp.

#include <cmath>

#include "flatarm/feedforward.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// One sample of the single-link feed-forward: y = theta + alpha and its derivatives, the
/// states and inputs from the inverse.
template <class Scalar>
using Sample = BasicSample<Scalar, Jet<Scalar>, MotionState<Scalar>>;

/// Result::Ok when every intermediate of the inverse stays finite over the whole polynomial
/// (and its held end jets), else FeedForwardOutOfRange. Why it is enough: on delta in [0, 1],
/// |y^(r)| <= sum_k |c_{k+r}| (k+r)!/k! T^-r, and the inverse (inverse.hpp) applied to these
/// bounds with |sin|, |cos| <= 1 and every term's magnitude added bounds each intermediate of
/// the actual inverse, so finite bounds mean a finite feed-forward (the bound overestimates by
/// a modest factor: only moves within that factor of the range are refused).
template <class Scalar, int N>
constexpr Result feedforward_range(const Model<Scalar>& md,
                                   const BoundaryPolynomial<Scalar, N>& poly) noexcept {
  constexpr const auto& pc = detail::kPlanConstants<Scalar, N>;
  constexpr int deg = BoundaryPolynomial<Scalar, N>::kDegree;
  const auto& c = poly.coefficients();
  const Scalar inv_T = Scalar(1) / poly.duration();
  Scalar Y[kJetOrder + 1]{};
  Scalar inv_Tr = Scalar(1);
  for (int r = 0; r <= kJetOrder; ++r) {
    Scalar acc = Scalar(0);
    for (int k = 0; k + r <= deg; ++k) acc += std::fabs(c[k + r]) * (pc.derivative[r][k] * inv_Tr);
    Y[r] = acc;
    inv_Tr *= inv_T;
  }
  const Scalar A = std::fabs(md.alpha_per_sin), B = md.alpha_per_yddot;
  const Scalar Ay1 = A * Y[1];
  const Scalar spring = std::fabs(md.mgh) + md.JL * Y[2];
  const Scalar alpha = spring * md.inv_Ks;
  const Scalar alpha_dot = Ay1 + B * Y[3];
  const Scalar alpha_ddot = A * Y[2] + Ay1 * Y[1] + B * Y[4];
  const Scalar theta_dot = Y[1] + alpha_dot;
  const Scalar torque = md.Jh * (Y[2] + alpha_ddot) + md.b * theta_dot + spring + md.fc;
  const Scalar current = torque * md.amps_per_nm;
  const Scalar voltage = md.volts_per_nm * torque + md.k_emf * theta_dot;
  // Every term is >= 0: their sum is finite exactly when each is (up to the range's end).
  const Scalar probe = Y[0] + alpha + current + voltage;
  return std::isfinite(probe) ? Result::Ok : Result::FeedForwardOutOfRange;
}

/// Rest-to-rest or general boundary-value feed-forward for the vertical flexible-joint arm.
/// Real-time: no allocation, no exceptions, no RTTI, no I/O; plan() does all the work that
/// does not depend on t, sample() is noexcept and branch-light.
template <class Scalar, int N = 4>
class Generator : public FeedForward<BoundaryPolynomial<Scalar, N>, Model<Scalar>> {
  using Base = FeedForward<BoundaryPolynomial<Scalar, N>, Model<Scalar>>;
  using Base::arm_;
  using Base::trajectory_;

 public:
  using Polynomial = BoundaryPolynomial<Scalar, N>;
  using Boundary = typename Polynomial::Boundary;

  /// Validates the parameters, the quantities derived from them, the boundary conditions and
  /// the times, and builds the polynomial: the one validation of a plan (the CLI and the C
  /// API report this Status). On failure *this is unchanged.
  Status plan(const Parameters<Scalar>& params, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    Model<Scalar> md{};
    const Status st = Model<Scalar>::make(params, md);
    if (!st.ok()) return st;
    return plan(md, from, to, t1, t2);
  }

  /// The same with a model made before (Model::make): replanning keeps the model this way.
  Status plan(const Model<Scalar>& md, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    Polynomial poly{};
    const Status st = build(md, poly, from, to, t1, t2);
    if (!st.ok()) return st;
    trajectory_ = poly;
    arm_ = md;
    return {};
  }

  Status plan_rest_to_rest(const Parameters<Scalar>& params, Scalar y1, Scalar y2, Scalar t1,
                           Scalar t2) noexcept {
    return plan(params, at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), t1, t2);
  }

  /// Builds `poly` and checks the feed-forward's range under `md` (the checks of plan()).
  static Status build(const Model<Scalar>& md, Polynomial& poly, const Boundary& from, const Boundary& to,
                      Scalar t1, Scalar t2) noexcept {
    Result r = poly.build(from, to, t1, t2);
    if (r == Result::NonFiniteBoundary) {
      // build() says so also when finite boundaries overflow its tables: name that.
      bool finite = true;
      for (int k = 0; k <= N; ++k) finite = finite && std::isfinite(from[k]) && std::isfinite(to[k]);
      if (finite) r = Result::PolynomialOutOfRange;
    }
    if (r == Result::Ok) r = feedforward_range(md, poly);
    return {r};
  }

  Generator() noexcept : Base(Polynomial{}, Model<Scalar>::from(Parameters<Scalar>::table1())) {}

  const Polynomial& polynomial() const noexcept { return trajectory_; }
  const Model<Scalar>& model() const noexcept { return arm_; }
};

using Generatord = Generator<double>;
using Generatorf = Generator<float>;

}  // namespace flatarm
