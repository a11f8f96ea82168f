#pragma once
/// @file generator.hpp
/// Plan + inverse: the feed-forward generator called once per control cycle.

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

/// One sample of the feed-forward.
template <class Scalar>
struct Sample {
  Scalar t{};
  Jet<Scalar> y{};          ///< flat output y = theta + alpha and its derivatives
  MotionState<Scalar> x{};  ///< states and inputs from the inverse
  Phase phase{Phase::Before};
};

/// Rest-to-rest or general boundary-value feed-forward for the vertical flexible-joint arm.
/// Real-time: no allocation, no exceptions, no RTTI, no I/O; plan() does all the work that
/// does not depend on t, sample() is noexcept and branch-light.
template <class Scalar, int N = 4>
class Generator {
 public:
  using Polynomial = BoundaryPolynomial<Scalar, N>;
  using Boundary = typename Polynomial::Boundary;

  /// Validates the parameters and builds the polynomial. On failure *this is unchanged.
  Status plan(const Parameters<Scalar>& params, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    const ParamCheck check = validate(params);
    if (!check.ok()) return {Result::InvalidParameter, check};
    // build() leaves the polynomial unchanged on failure, so no copy is needed here.
    const Result r = polynomial_.build(from, to, t1, t2);
    if (r != Result::Ok) return {r, {}};
    model_ = Model<Scalar>::from(params);
    return {};
  }

  Status plan_rest_to_rest(const Parameters<Scalar>& params, Scalar y1, Scalar y2, Scalar t1,
                           Scalar t2) noexcept {
    return plan(params, at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), t1, t2);
  }

  /// The feed-forward at time t, written into out. Returns out.phase.
  Phase sample(Scalar t, Sample<Scalar>& out) const noexcept {
    out.t = t;
    out.phase = polynomial_.evaluate(t, out.y);
    inverse(model_, out.y, out.x);
    return out.phase;
  }

  const Polynomial& polynomial() const noexcept { return polynomial_; }
  const Model<Scalar>& model() const noexcept { return model_; }

 private:
  Polynomial polynomial_{};
  Model<Scalar> model_{Model<Scalar>::from(Parameters<Scalar>::table1())};
};

using Generatord = Generator<double>;
using Generatorf = Generator<float>;

}  // namespace flatarm
