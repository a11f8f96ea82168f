// The trajectory concept everywhere: the via-point sequence and a replanned trajectory driven
// through FeedForward sample exactly as their pieces do; replanning keeps the running model;
// the generic Coulomb sign-change finder agrees with the former per-generator search (kept
// here as the reference); no allocation.

#include <cmath>
#include <cstring>
#include <vector>

#include "alloc_counter.hpp"
#include "flatarm/replan.hpp"
#include "flatarm/sequence.hpp"
#include "flatarm/sign_changes.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

static_assert(is_trajectory_v<BoundaryPolynomial<double>>);
static_assert(is_trajectory_v<PiecewisePolynomial<float, 8>>);
static_assert(is_trajectory_v<ReplannedPolynomial<double>>);
static_assert(!is_trajectory_v<Model<double>>);

template <class Scalar>
class TrajectoryTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(TrajectoryTest, Scalars);

template <class S>
bool same_bits(const Sample<S>& a, const Sample<S>& b) {
  return std::memcmp(&a.y, &b.y, sizeof a.y) == 0 && std::memcmp(&a.x, &b.x, sizeof a.x) == 0 &&
         a.phase == b.phase && a.t == b.t;
}

TYPED_TEST(TrajectoryTest, SequenceThroughFeedForwardIsItsSegmentsThroughTheModel) {
  using S = TypeParam;
  auto g = test::rng(41);
  const Parameters<S> p = Parameters<S>::table1();
  for (ViaShape shape : {ViaShape::Rest, ViaShape::Smooth}) {
    Via<S> via[5];
    S t = S(0.2);
    for (auto& v : via) {
      t += test::uniform<S>(g, 0.3, 1.2);
      v = {test::uniform<S>(g, -1, 1), t};
    }
    Sequence<S, 8> seq;
    ASSERT_TRUE(seq.plan(p, S(0.1), S(0.2), via, 5, shape).ok());
    // The joins are the breakpoints.
    S bp[8];
    ASSERT_EQ(seq.trajectory().breakpoints(bp, 8), 4);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(bp[i], via[i].t);
    EXPECT_EQ(seq.trajectory().breakpoints(bp, 2), 4);  // the count even when capped
    EXPECT_EQ(seq.t_start(), S(0.2));
    EXPECT_EQ(seq.t_end(), via[4].t);
    const Model<S> md = Model<S>::from(p);
    EXPECT_EQ(std::memcmp(&seq.arm(), &md, sizeof md), 0);
    for (int i = 0; i < 5; ++i) {
      const FeedForward<BoundaryPolynomial<S>, Model<S>> piece(seq.segment(i), md);
      const S a = seq.segment(i).t1(), b = seq.segment(i).t2();
      for (int k = 1; k < 50; ++k) {  // strictly inside: a joint belongs to the earlier segment
        const S tk = a + (b - a) * S(k) / S(50);
        Sample<S> s1{}, s2{};
        seq.sample(tk, s1);
        piece.sample(tk, s2);
        EXPECT_TRUE(same_bits(s1, s2)) << "segment " << i << " t = " << tk;
        EXPECT_EQ(s1.phase, Phase::Moving);
      }
    }
    Sample<S> s{};
    EXPECT_EQ(seq.sample(S(0), s), Phase::Before);
    EXPECT_EQ(seq.sample(t + S(1), s), Phase::After);
    EXPECT_EQ(seq.sample(via[1].t, s), Phase::Moving);  // a joint: not the segment's own After
  }
}

TYPED_TEST(TrajectoryTest, ReplannedThroughFeedForwardKeepsTheRunningModelAndIsC4AtTheSwitch) {
  using S = TypeParam;
  auto g = test::rng(43);
  const S eps = std::numeric_limits<S>::epsilon();
  Parameters<S> p = Parameters<S>::table1();
  p.m = S(0.5);  // not Table 1: the replanned feed-forward must keep this model
  for (int c = 0; c < 20; ++c) {
    Generator<S> gen;
    const S T = test::uniform<S>(g, 0.5, 2);
    ASSERT_TRUE(gen.plan_rest_to_rest(p, S(0), test::uniform<S>(g, -1, 1), S(0), T).ok());
    const S t_r = test::uniform<S>(g, 0.1, 0.9) * T;
    const S y_new = test::uniform<S>(g, -1, 1), t_end = t_r + test::uniform<S>(g, 0.3, 2);
    Replanned<S> rp;
    const long before = test::allocations();
    ASSERT_TRUE(replan_to_rest(gen, t_r, y_new, t_end, rp).ok());
    Generator<S> in_place = gen;
    ASSERT_TRUE(replan_to_rest(in_place, t_r, y_new, t_end).ok());
    Sample<S> a{}, b{};
    for (int k = 0; k <= 100; ++k) {
      const S tk = (t_end + S(0.5)) * S(k) / S(100);
      rp.sample(tk, a);
      (tk < t_r ? gen : in_place).sample(tk, b);
      if (tk < t_r && b.phase == Phase::After) b.phase = Phase::Moving;
      EXPECT_TRUE(same_bits(a, b)) << "case " << c << " t = " << tk;
    }
    EXPECT_EQ(test::allocations(), before);
    EXPECT_EQ(std::memcmp(&rp.arm(), &gen.model(), sizeof gen.model()), 0);
    EXPECT_EQ(std::memcmp(&in_place.model(), &gen.model(), sizeof gen.model()), 0);
    S bp[2];
    ASSERT_EQ(rp.trajectory().breakpoints(bp, 2), 1);
    EXPECT_EQ(bp[0], t_r);
    EXPECT_EQ(rp.t_start(), S(0));
    EXPECT_EQ(rp.t_end(), t_end);
    // C^4 at the switch: the one-sided jets agree to round-off of their scale.
    Jet<S> left{}, right{};
    gen.polynomial().evaluate(t_r, left);
    rp.trajectory().after().evaluate(t_r, right);
    for (int k = 0; k <= kJetOrder; ++k) EXPECT_NEAR_REL(left[k], right[k], S(16) * eps) << k;
    EXPECT_EQ(rp.sample(std::numeric_limits<S>::quiet_NaN(), a), Phase::InvalidTime);
    EXPECT_EQ(rp.sample(t_end + S(1), a), Phase::After);
    EXPECT_EQ(rp.sample(S(-1), a), Phase::Before);
  }
  // Failures leave the output as it was.
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(p, S(0), S(1), S(0), S(1)).ok());
  Replanned<S> rp;
  ASSERT_TRUE(replan_to_rest(gen, S(0.5), S(0), S(2), rp).ok());
  EXPECT_EQ(replan_to_rest(gen, S(0.5), S(0), S(0.5), rp).result, Result::EmptyInterval);
  EXPECT_EQ(replan_to_rest(gen, std::numeric_limits<S>::infinity(), S(0), S(2), rp).result,
            Result::NonFiniteTime);
  EXPECT_EQ(rp.t_end(), S(2));
}

/// The search that sim::theta_dot_sign_changes did before the generic finder (verbatim, on
/// one generator): the reference the generic one must reproduce.
std::vector<double> old_theta_dot_sign_changes(const Generatord& generator) {
  auto planned_theta_dot = [](const Generatord& gen, double t) {
    Sample<double> s;
    gen.sample(t, s);
    return s.x.theta_dot;
  };
  auto sign = [](double v) { return (v > 0) - (v < 0); };
  constexpr int kGrid = 4096;
  const double t1 = generator.polynomial().t1(), t2 = generator.polynomial().t2();
  std::vector<double> out;
  double last_t = t1;
  int last_sign = 0;
  for (int k = 1; k < kGrid; ++k) {
    const double t = t1 + (t2 - t1) * k / kGrid;
    const int s = sign(planned_theta_dot(generator, t));
    if (s == 0) continue;
    if (last_sign != 0 && s != last_sign) {
      double lo = last_t, hi = t;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (sign(planned_theta_dot(generator, mid)) == last_sign ? lo : hi) = mid;
      }
      out.push_back(hi);
    }
    last_sign = s;
    last_t = t;
  }
  return out;
}

template <class FF>
std::vector<typename FF::Scalar> generic_changes(const FF& ff) {
  std::vector<typename FF::Scalar> out;
  for_each_sign_change(ff, [&out](typename FF::Scalar t, int j) {
    EXPECT_EQ(j, 0);
    out.push_back(t);
  });
  return out;
}

TEST(SignChanges, GenericFinderReproducesTheFormerSearchOnGeneratorsAndSequences) {
  auto g = test::rng(47);
  const Parameters<double> p = Parameters<double>::table1();
  int changes = 0;
  for (int c = 0; c < 20; ++c) {
    // General boundary conditions give moves whose theta' reverses inside.
    Generatord gen;
    Generatord::Boundary from{}, to{};
    from[0] = test::uniform<double>(g, -1, 1);
    from[1] = test::uniform<double>(g, -2, 2);
    to[0] = test::uniform<double>(g, -1, 1);
    to[1] = test::uniform<double>(g, -2, 2);
    ASSERT_TRUE(gen.plan(p, from, to, 0.3, 0.3 + test::uniform<double>(g, 0.5, 3)).ok());
    const std::vector<double> ref = old_theta_dot_sign_changes(gen);
    EXPECT_EQ(generic_changes(gen), ref) << "case " << c;
    changes += static_cast<int>(ref.size());
    // Each change is a real sign change of theta' (independent check of the reference).
    for (double t : ref) {
      Sample<double> l{}, r{};
      gen.sample(std::nextafter(t, -1.0), l);
      gen.sample(t, r);
      EXPECT_NE(sgn(l.x.theta_dot), sgn(r.x.theta_dot));
    }
  }
  EXPECT_GT(changes, 10);  // the cases do exercise reversals

  // A sequence: the former code searched a throw-away generator per segment.
  // Short segments: theta' reverses inside each (as in the 0.3 s paper move).
  Via<double> via[4] = {{0.06, 0.3}, {0.0, 0.6}, {0.1, 0.9}, {0.05, 1.5}};
  Sequence<double, 8> seq;
  ASSERT_TRUE(seq.plan(p, 0.0, 0.0, via, 4).ok());
  std::vector<double> ref;
  for (int i = 0; i < seq.segments(); ++i) {
    const auto& poly = seq.segment(i);
    Generatord seg;
    ASSERT_TRUE(seg.plan(p, poly.start_jet(), poly.end_jet(), poly.t1(), poly.t2()).ok());
    for (double t : old_theta_dot_sign_changes(seg)) ref.push_back(t);
  }
  EXPECT_FALSE(ref.empty());
  EXPECT_EQ(generic_changes(seq), ref);
}

TEST(SignChanges, FloatFeedForwardFindsTheDoubleChangesToFloatResolution) {
  const Parameters<double> p = Parameters<double>::table1();
  Generatord gd;
  Generatorf gf;
  Generatord::Boundary from{}, to{};
  from[1] = 1.5;
  to[0] = 0.2;
  to[1] = -1.0;
  ASSERT_TRUE(gd.plan(p, from, to, 0.0, 2.0).ok());
  Generatorf::Boundary ff{}, tf{};
  for (int k = 0; k <= 4; ++k) {
    ff[k] = float(from[k]);
    tf[k] = float(to[k]);
  }
  ASSERT_TRUE(gf.plan(p.cast<float>(), ff, tf, 0.0f, 2.0f).ok());
  const std::vector<double> d = generic_changes(gd);
  const std::vector<float> f = generic_changes(gf);
  ASSERT_EQ(d.size(), f.size());
  ASSERT_FALSE(d.empty());
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(double(f[i]), d[i], 1e-4) << i;
}

}  // namespace
}  // namespace flatarm
