// Replanning mid-move: the new plan's jet equals the old one at t_r to round-off (C^4), so
// the voltage is continuous there; it reaches the new target; no allocation.

#include <cmath>

#include "alloc_counter.hpp"
#include "flatarm/replan.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

template <class Scalar>
class ReplanTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(ReplanTest, Scalars);

TYPED_TEST(ReplanTest, JetIsContinuousAtTheSwitchAndTheNewTargetIsReached) {
  using S = TypeParam;
  auto g = test::rng(21);
  const Parameters<S> p = Parameters<S>::table1();
  const S eps = std::numeric_limits<S>::epsilon();
  for (int c = 0; c < 50; ++c) {
    const S T = test::uniform<S>(g, 0.2, 2);
    Generator<S> gen;
    ASSERT_TRUE(
        gen.plan_rest_to_rest(p, test::uniform<S>(g, -1, 1), test::uniform<S>(g, -1, 1), S(0), T).ok());
    const S t_r = test::uniform<S>(g, 0.05, 0.95) * T;
    Sample<S> before{}, after{};
    gen.sample(t_r, before);
    BoundaryJet<S, 4> target = at_rest<S, 4>(test::uniform<S>(g, -1, 1));
    if (c % 2) target[1] = test::uniform<S>(g, -0.5, 0.5);  // arrive moving
    const S t_end = t_r + test::uniform<S>(g, 0.2, 2);
    ASSERT_TRUE(replan(gen, t_r, target, t_end).ok());
    gen.sample(t_r, after);
    // Each derivative to a few ulp of its own scale (the build divides and multiplies by T^r).
    for (int k = 0; k <= kJetOrder; ++k)
      EXPECT_NEAR_REL(after.y[k], before.y[k], S(16) * eps) << "derivative " << k << " case " << c;
    if (sgn(after.x.theta_dot) == sgn(before.x.theta_dot)) {
      EXPECT_NEAR_REL(after.x.voltage, before.x.voltage, S(64) * eps * S(1e3)) << "case " << c;
    }
    // The new plan ends on the new target.
    Sample<S> end{};
    gen.sample(t_end, end);
    for (int k = 0; k <= 4; ++k) EXPECT_NEAR_REL(end.y[k], target[k], test::Tol<S>::identity) << k;
  }
}

TYPED_TEST(ReplanTest, AJumpIsOnlyInTheFifthDerivative) {
  // Just after t_r the old and new jets part like h^(5-k): C^4, not C^5.
  using S = TypeParam;
  const Parameters<S> p = Parameters<S>::table1();
  Generator<S> old_plan, gen;
  ASSERT_TRUE(old_plan.plan_rest_to_rest(p, S(0), S(1), S(0), S(1)).ok());
  gen = old_plan;
  ASSERT_TRUE(replan_to_rest(gen, S(0.4), S(-0.5), S(1.4)).ok());
  Jet<S> a{}, b{};
  const S h = S(1e-2);
  old_plan.polynomial().evaluate(S(0.4) + h, a);
  gen.polynomial().evaluate(S(0.4) + h, b);
  const S d4 = std::fabs(a[4] - b[4]), d3 = std::fabs(a[3] - b[3]);
  EXPECT_GT(d4, S(0));
  EXPECT_NEAR_REL(d3 / d4, h / S(2), S(0.1) * h);  // Taylor: Δy''' ≈ Δy5 h²/2, Δy'''' ≈ Δy5 h
}

TYPED_TEST(ReplanTest, RejectsBadTimesAndLeavesThePlan) {
  using S = TypeParam;
  const Parameters<S> p = Parameters<S>::table1();
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(p, S(0), S(1), S(0), S(1)).ok());
  EXPECT_EQ(replan_to_rest(gen, S(0.5), S(2), S(0.5)).result, Result::EmptyInterval);
  EXPECT_EQ(replan_to_rest(gen, std::numeric_limits<S>::quiet_NaN(), S(2), S(3)).result,
            Result::NonFiniteTime);
  EXPECT_EQ(gen.polynomial().t2(), S(1));
}

TYPED_TEST(ReplanTest, NeverAllocates) {
  using S = TypeParam;
  const Parameters<S> p = Parameters<S>::table1();
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(p, S(0), S(1), S(0), S(1)).ok());
  Sample<S> s{};
  const long before = test::allocations();
  S t = S(0);
  for (int i = 0; i < 200; ++i) {
    t += S(0.01);
    (void)replan_to_rest(gen, t, S(i % 2 ? 1 : -1), t + S(1));
    gen.sample(t + S(0.005), s);
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(s.x.voltage));
}

}  // namespace
}  // namespace flatarm
