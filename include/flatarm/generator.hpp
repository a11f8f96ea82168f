#pragma once
/// @file generator.hpp
/// Plan + inverse: the single-link feed-forward generator called once per control cycle, the
/// pair (boundary polynomial, single-link model) of feedforward.hpp.

#include "flatarm/feedforward.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// Outcome of Generator::plan; names the bad parameter when there is one.
struct Status {
  Result result{Result::Ok};
  ParamCheck param{};
  constexpr bool ok() const noexcept { return result == Result::Ok; }
};

/// One sample of the single-link feed-forward: y = theta + alpha and its derivatives, the
/// states and inputs from the inverse.
template <class Scalar>
using Sample = BasicSample<Scalar, Jet<Scalar>, MotionState<Scalar>>;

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

  /// Validates the parameters and builds the polynomial. On failure *this is unchanged.
  Status plan(const Parameters<Scalar>& params, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    const ParamCheck check = validate(params);
    if (!check.ok()) return {Result::InvalidParameter, check};
    // build() leaves the polynomial unchanged on failure, so no copy is needed here.
    const Result r = trajectory_.build(from, to, t1, t2);
    if (r != Result::Ok) return {r, {}};
    arm_ = Model<Scalar>::from(params);
    return {};
  }

  Status plan_rest_to_rest(const Parameters<Scalar>& params, Scalar y1, Scalar y2, Scalar t1,
                           Scalar t2) noexcept {
    return plan(params, at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), t1, t2);
  }

  Generator() noexcept : Base(Polynomial{}, Model<Scalar>::from(Parameters<Scalar>::table1())) {}

  const Polynomial& polynomial() const noexcept { return trajectory_; }
  const Model<Scalar>& model() const noexcept { return arm_; }
};

using Generatord = Generator<double>;
using Generatorf = Generator<float>;

}  // namespace flatarm
