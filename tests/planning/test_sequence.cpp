// Via-point sequences: C^4 at every joint (rest and smooth via points), the whole sequence in
// one generator, minimum-time segments under limits, errors, and no allocation.

#include <cmath>

#include "alloc_counter.hpp"
#include "flatarm/sequence.hpp"
#include "flatarm_test.hpp"
#include "limits_check.hpp"

namespace flatarm {
namespace {

template <class Scalar>
class SequenceTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(SequenceTest, Scalars);

template <class S, int M>
void expect_c4_at_joints(const Sequence<S, M>& seq) {
  const S eps = std::numeric_limits<S>::epsilon();
  for (int i = 0; i + 1 < seq.segments(); ++i) {
    const S t = seq.segment(i).t2();
    Jet<S> left{}, right{};
    EXPECT_EQ(seq.segment(i).evaluate(t, left), Phase::Moving);
    EXPECT_EQ(seq.segment(i + 1).evaluate(t, right), Phase::Moving);
    for (int k = 0; k <= kJetOrder; ++k)
      EXPECT_NEAR_REL(left[k], right[k], S(16) * eps) << "joint " << i << " derivative " << k;
  }
}

TYPED_TEST(SequenceTest, IsC4AtEveryJointForRestAndSmoothViaPoints) {
  using S = TypeParam;
  auto g = test::rng(31);
  for (ViaShape shape : {ViaShape::Rest, ViaShape::Smooth}) {
    for (int c = 0; c < 10; ++c) {
      Via<S> via[6];
      S t = S(0.5);
      for (auto& v : via) {
        t += test::uniform<S>(g, 0.2, 1.5);
        v = {test::uniform<S>(g, -1.5, 1.5), t};
      }
      Sequence<S, 8> seq;
      ASSERT_TRUE(seq.plan(Parameters<S>::table1(), S(0.1), S(0.5), via, 6, shape).ok());
      ASSERT_EQ(seq.segments(), 6);
      expect_c4_at_joints(seq);
      // sample() passes every via point at its time and agrees with the segment there.
      for (int i = 0; i < 6; ++i) {
        Sample<S> s{};
        EXPECT_EQ(seq.sample(via[i].t, s), Phase::Moving);
        EXPECT_NEAR_REL(s.y[0], via[i].y, test::Tol<S>::identity);
        if (shape == ViaShape::Rest) { EXPECT_NEAR(s.y[1], S(0), test::Tol<S>::identity); }
      }
      Sample<S> s{};
      EXPECT_EQ(seq.sample(S(0.4), s), Phase::Before);
      EXPECT_EQ(s.y[0], S(0.1));
      EXPECT_EQ(seq.sample(t + S(1), s), Phase::After);
      EXPECT_NEAR_REL(s.y[0], via[5].y, test::Tol<S>::identity);
    }
  }
}

TEST(Sequence, SmoothViaPointsPassThroughMovingAndStopAtReversals) {
  const Via<double> via[3] = {{0.5, 1}, {1.0, 2}, {0.2, 3}};
  Sequence<double, 4> seq;
  ASSERT_TRUE(seq.plan(Parameters<double>::table1(), 0.0, 0.0, via, 3, ViaShape::Smooth).ok());
  Sample<double> s{};
  seq.sample(1.0, s);
  EXPECT_NEAR(s.y[1], 0.5, 1e-12);  // chords 0.5 and 0.5 rad/s: harmonic mean 0.5
  seq.sample(2.0, s);
  EXPECT_NEAR(s.y[1], 0.0, 1e-12);  // 1.0 is a reversal
}

TEST(Sequence, MinimumTimeSegmentsMeetTheLimitsOverTheWholeSequence) {
  const Parameters<double> p = Parameters<double>::table1();
  Limits<double> lim{};
  lim.voltage = 15;
  Via<double> via[4] = {{0.06, NAN}, {1.0, NAN}, {0.5, 5.0}, {-0.5, NAN}};
  const Status filled = fill_min_times(p, lim, 0.0, 1.0, via, 4);
  ASSERT_TRUE(filled.ok());
  EXPECT_EQ(filled.segment, -1);
  EXPECT_NEAR(via[0].t - 1.0, min_time_rest_to_rest(p, 0.0, 0.06, lim).duration, 1e-12);
  EXPECT_EQ(via[2].t, 5.0);  // given times are kept
  Sequence<double, 4> seq;
  ASSERT_TRUE(seq.plan(p, 0.0, 1.0, via, 4).ok());
  expect_c4_at_joints(seq);
  const double ratio = test::worst_ratio(test::grid_peaks(seq, seq.t_start(), seq.t_end(), 1e5), lim);
  EXPECT_LE(ratio, 1.0);
  EXPECT_GT(ratio, 0.99);
  // An impossible limit names the segment.
  lim.voltage = 8;
  Via<double> more[2] = {{0.0, 2.0}, {1.0, NAN}};
  const Status failed = fill_min_times(p, lim, 0.0, 0.0, more, 2);
  EXPECT_EQ(failed.result, Result::InfeasibleInRange);
  EXPECT_EQ(failed.segment, 1);
}

TYPED_TEST(SequenceTest, ErrorsAreReportedAndLeaveTheSequence) {
  using S = TypeParam;
  const Parameters<S> p = Parameters<S>::table1();
  Sequence<S, 2> seq;
  const Via<S> ok[2] = {{S(1), S(1)}, {S(0), S(2)}};
  ASSERT_TRUE(seq.plan(p, S(0), S(0), ok, 2).ok());
  const Via<S> three[3] = {{S(1), S(1)}, {S(0), S(2)}, {S(1), S(3)}};
  EXPECT_EQ(seq.plan(p, S(0), S(0), three, 3).result, Result::TooManySegments);
  EXPECT_EQ(seq.plan(p, S(0), S(0), three, 0).result, Result::NoSegments);
  const Via<S> untimed[2] = {{S(1), S(1)}, {S(0), std::numeric_limits<S>::quiet_NaN()}};
  const Status m = seq.plan(p, S(0), S(0), untimed, 2);
  EXPECT_EQ(m.result, Result::MissingTime);
  EXPECT_EQ(m.segment, 1);
  const Via<S> backwards[2] = {{S(1), S(1)}, {S(0), S(0.5)}};
  const Status b = seq.plan(p, S(0), S(0), backwards, 2);
  EXPECT_EQ(b.result, Result::EmptyInterval);
  EXPECT_EQ(b.segment, 1);
  EXPECT_EQ(seq.t_end(), S(2));
}

TYPED_TEST(SequenceTest, PlanAndSampleNeverAllocate) {
  using S = TypeParam;
  const Parameters<S> p = Parameters<S>::table1();
  Sequence<S, 16> seq;
  Via<S> via[16];
  for (int i = 0; i < 16; ++i) via[i] = {S(i % 3) * S(0.3), S(i + 1)};
  Sample<S> s{};
  S sum = 0;
  const long before = test::allocations();
  for (int r = 0; r < 20; ++r) {
    (void)seq.plan(p, S(0), S(0), via, 16, r % 2 ? ViaShape::Smooth : ViaShape::Rest);
    for (int k = -10; k < 1800; ++k) {
      seq.sample(S(k) / S(100), s);
      sum += s.x.voltage;
    }
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace flatarm
