#pragma once
/// @file chain/generator.hpp
/// The chain's feed-forward: N boundary polynomials with common t1, t2 (one per joint, the
/// flat output q) and the chain model's inverse, the pair of feedforward.hpp. With N = 1 it is
/// the single-link Generator (generator.hpp) with the link written as a chain.

#include <array>

#include "flatarm/chain/description.hpp"
#include "flatarm/chain/model.hpp"
#include "flatarm/feedforward.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"
#include "flatarm/trajectory.hpp"

namespace flatarm::chain {

/// One boundary polynomial per joint over the same [t1, t2]: the trajectory concept with
/// Flat = JointJets<Scalar, N>.
template <class ScalarT, int N, int Order = 4>
class ChainPolynomial {
 public:
  using Scalar = ScalarT;
  using Flat = JointJets<Scalar, N>;
  using Joint = BoundaryPolynomial<Scalar, Order>;
  using Boundary = std::array<BoundaryJet<Scalar, Order>, N>;  ///< per joint q, q', ..., q^(Order)

  /// Builds every joint's polynomial; on failure none is changed. `failed` (if given) gets the
  /// first joint whose boundary is at fault.
  Result build(const Boundary& from, const Boundary& to, Scalar t1, Scalar t2,
               int* failed = nullptr) noexcept {
    std::array<Joint, N> next{};
    for (int j = 0; j < N; ++j) {
      const Result r = next[j].build(from[j], to[j], t1, t2);
      if (r != Result::Ok) {
        if (failed != nullptr) *failed = j;
        return r;
      }
    }
    joints_ = next;
    return Result::Ok;
  }

  /// Rest-to-rest: every derivative zero at both ends.
  Result build_rest_to_rest(const std::array<Scalar, N>& from, const std::array<Scalar, N>& to, Scalar t1,
                            Scalar t2, int* failed = nullptr) noexcept {
    Boundary a{}, b{};
    for (int j = 0; j < N; ++j) {
      a[j] = at_rest<Scalar, Order>(from[j]);
      b[j] = at_rest<Scalar, Order>(to[j]);
    }
    return build(a, b, t1, t2, failed);
  }

  /// Every joint's q ... q'''' at t; the phase is common (same t1, t2).
  Phase evaluate(Scalar t, Flat& out) const noexcept {
    Phase phase = Phase::Moving;
    for (int j = 0; j < N; ++j) phase = joints_[j].evaluate(t, out[j]);
    return phase;
  }

  Scalar t_start() const noexcept { return joints_[0].t_start(); }
  Scalar t_end() const noexcept { return joints_[0].t_end(); }
  int breakpoints(Scalar* /*out*/, int /*capacity*/) const noexcept { return 0; }
  const Joint& joint(int j) const noexcept { return joints_[j]; }

 private:
  std::array<Joint, N> joints_{};
};

/// One sample of the chain's feed-forward.
template <class Scalar, int N>
using ChainSample = BasicSample<Scalar, JointJets<Scalar, N>, ChainState<Scalar, N>>;

/// The chain's feed-forward generator. Real-time: no allocation, no exceptions; plan() does
/// everything that does not depend on t, sample() is one polynomial evaluation per joint and
/// one Newton-Euler pass in Taylor arithmetic.
template <class Scalar, int N, int Order = 4>
class ChainGenerator : public FeedForward<ChainPolynomial<Scalar, N, Order>, ChainModel<Scalar, N>> {
  using Base = FeedForward<ChainPolynomial<Scalar, N, Order>, ChainModel<Scalar, N>>;
  using Base::arm_;
  using Base::trajectory_;

 public:
  using Polynomial = ChainPolynomial<Scalar, N, Order>;
  using Boundary = typename Polynomial::Boundary;
  using Model = ChainModel<Scalar, N>;

  ChainGenerator() noexcept = default;

  /// Validates the description and builds the polynomials. On failure *this is unchanged.
  Status plan(const ChainDescription<Scalar, N>& description, const Boundary& from, const Boundary& to,
              Scalar t1, Scalar t2) noexcept {
    const Status check = validate(description);
    if (!check.ok()) return check;
    int joint = -1;
    const Result r = trajectory_.build(from, to, t1, t2, &joint);
    if (r != Result::Ok) return {r, Field::none, -1, joint};
    arm_ = Model::from(description);
    return {};
  }

  Status plan_rest_to_rest(const ChainDescription<Scalar, N>& description, const std::array<Scalar, N>& from,
                           const std::array<Scalar, N>& to, Scalar t1, Scalar t2) noexcept {
    Boundary a{}, b{};
    for (int j = 0; j < N; ++j) {
      a[j] = at_rest<Scalar, Order>(from[j]);
      b[j] = at_rest<Scalar, Order>(to[j]);
    }
    return plan(description, a, b, t1, t2);
  }

  const Polynomial& polynomial() const noexcept { return trajectory_; }
  const Model& model() const noexcept { return arm_; }
};

}  // namespace flatarm::chain
