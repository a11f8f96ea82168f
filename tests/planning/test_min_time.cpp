// Minimum duration under limits: on random moves the chosen T meets every limit on a 100 kHz
// grid and T * 0.99 violates one; infeasible limits are detected and named.

#include <cmath>
#include <cstdio>

#include "flatarm/generator.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm_test.hpp"
#include "limits_check.hpp"

namespace flatarm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  BoundaryJet<double, 4> from, to;
  Limits<double> lim;
};

// Limits above the static needs of Table 1 (|V| <= 9.6 V, |tau| <= 1.98 N m, |alpha| <= 0.15
// rad, |i| <= 3.7 A for any hold or slow move), so every case has a solution.
Case random_case(std::mt19937_64& g, int c) {
  Case k{};
  const double y1 = test::uniform<double>(g, -1.5, 1.5);
  const double step = test::uniform<double>(g, 0.05, 2.0) * (c % 2 ? 1 : -1);
  k.from = at_rest<double, 4>(y1);
  k.to = at_rest<double, 4>(y1 + step);
  k.lim.voltage = test::uniform<double>(g, 11, 24);
  if (c % 3 == 1) k.lim.torque = test::uniform<double>(g, 2.2, 4);
  if (c % 4 == 2) k.lim.deflection = test::uniform<double>(g, 0.16, 0.4);
  if (c % 5 == 3) k.lim.current = test::uniform<double>(g, 3.8, 6);
  return k;
}

TEST(MinTime, RandomMovesMeetTheLimitsOnA100kHzGridAndOnePercentLessDoesNot) {
  auto g = test::rng(5);
  int limited_by[kQuantityCount + 1] = {};
  for (int c = 0; c < 16; ++c) {
    const Case k = random_case(g, c);
    const MinTime<double> mt = min_time<double>(Parameters<double>::table1(), k.from, k.to, k.lim);
    ASSERT_TRUE(mt.ok()) << describe(mt.status) << " case " << c;
    EXPECT_TRUE(mt.lower_certified) << "case " << c;
    EXPECT_LE(mt.duration / mt.lower, 1.005 + 1e-12);
    ++limited_by[static_cast<int>(mt.limiting)];

    Generatord gen;
    ASSERT_TRUE(gen.plan(Parameters<double>::table1(), k.from, k.to, 0.0, mt.duration).ok());
    Quantity q = Quantity::None;
    const double at_T = test::worst_ratio(test::grid_peaks(gen, 0.0, mt.duration, 1e5), k.lim, &q);
    EXPECT_LE(at_T, 1.0) << "case " << c << ": " << describe(q) << " exceeded at T = " << mt.duration;
    EXPECT_GT(at_T, 0.99) << "case " << c << ": the limit is not even approached";

    ASSERT_TRUE(gen.plan(Parameters<double>::table1(), k.from, k.to, 0.0, 0.99 * mt.duration).ok());
    const double at_99 = test::worst_ratio(test::grid_peaks(gen, 0.0, 0.99 * mt.duration, 1e5), k.lim, &q);
    EXPECT_GT(at_99, 1.0) << "case " << c << ": 0.99 T = " << 0.99 * mt.duration << " still feasible";
    EXPECT_EQ(q, mt.limiting) << "case " << c;
  }
  std::printf("limited by voltage %d, torque %d, deflection %d, current %d\n", limited_by[1], limited_by[2],
              limited_by[3], limited_by[4]);
  EXPECT_GT(limited_by[static_cast<int>(Quantity::Voltage)], 0);
  EXPECT_EQ(limited_by[static_cast<int>(Quantity::None)], 0);
}

TEST(MinTime, MovingBoundariesToo) {
  // Non-rest boundary conditions: long moves overshoot, so feasibility is not monotone in T.
  auto g = test::rng(6);
  int checked = 0;
  for (int c = 0; c < 8; ++c) {
    BoundaryJet<double, 4> a = at_rest<double, 4>(test::uniform<double>(g, -1, 1));
    BoundaryJet<double, 4> b = at_rest<double, 4>(test::uniform<double>(g, -1, 1));
    a[1] = test::uniform<double>(g, -2, 2);
    b[1] = test::uniform<double>(g, -2, 2);
    a[2] = test::uniform<double>(g, -5, 5);
    const Limits<double> lim{24, kInf, kInf, kInf};
    const MinTime<double> mt = min_time<double>(Parameters<double>::table1(), a, b, lim);
    if (mt.status.result == Result::InfeasibleAtBoundary) continue;  // e.g. a[2] needs > 24 V at t1
    ASSERT_TRUE(mt.ok()) << describe(mt.status) << " case " << c;
    Generatord gen;
    ASSERT_TRUE(gen.plan(Parameters<double>::table1(), a, b, 0.0, mt.duration).ok());
    EXPECT_LE(test::worst_ratio(test::grid_peaks(gen, 0.0, mt.duration, 1e5), lim), 1.0) << "case " << c;
    ASSERT_TRUE(gen.plan(Parameters<double>::table1(), a, b, 0.0, 0.99 * mt.duration).ok());
    EXPECT_GT(test::worst_ratio(test::grid_peaks(gen, 0.0, 0.99 * mt.duration, 1e5), lim), 1.0)
        << "case " << c;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

TEST(MinTime, FloatApiMeetsTheLimitsWithTheFloatGenerator) {
  auto g = test::rng(7);
  for (int c = 0; c < 4; ++c) {
    const float y1 = test::uniform<float>(g, -1, 1), y2 = test::uniform<float>(g, -1, 1);
    Limits<float> lim{};
    lim.voltage = 15;
    const MinTime<float> mt = min_time_rest_to_rest(Parameters<float>::table1(), y1, y2, lim);
    ASSERT_TRUE(mt.ok()) << describe(mt.status);
    Generatorf gen;
    ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<float>::table1(), y1, y2, 0.0f, mt.duration).ok());
    // Float evaluation of the feed-forward itself rounds at about 1e-5 relative.
    EXPECT_LE(test::worst_ratio(test::grid_peaks(gen, 0.0f, mt.duration, 1e5), lim), 1.0 + 1e-4);
  }
}

TEST(MinTime, ThePapersMoveUnder15V) {
  Limits<double> lim{};
  lim.voltage = 15;
  const MinTime<double> mt = min_time_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, lim);
  ASSERT_TRUE(mt.ok());
  EXPECT_EQ(mt.limiting, Quantity::Voltage);
  // Measured: 0.1453 s (docs/planning.md); the bracket is within 0.5 %.
  EXPECT_NEAR(mt.duration, 0.1453, 0.002);
  EXPECT_LT(mt.evaluations, 60);
}

TEST(MinTime, VoltageBelowTheHoldingNeedIsInfeasible) {
  // Moving at any speed needs Rm/(Kg Km) (fc + |m g h sin y|) > 8.4 V; 8 V never suffices.
  const Parameters<double> p = Parameters<double>::table1();
  Limits<double> lim{};
  lim.voltage = 8;
  const MinTime<double> mt = min_time_rest_to_rest(p, 0.0, 1.0, lim);
  EXPECT_EQ(mt.status.result, Result::InfeasibleInRange);
  EXPECT_EQ(mt.limiting, Quantity::Voltage);
  const double need = p.Rm / (p.Kg * p.Km) * (p.fc + std::fabs(p.m * p.g * p.h) * std::sin(1.0));
  // The least violation over the scan is the slow move's: the static need at y = 1.
  EXPECT_NEAR(mt.ratio * lim.voltage, need, 0.01 * need);
  EXPECT_LT(mt.evaluations, 70);
}

TEST(MinTime, TheUpm1503CurrentLimitCannotOvercomeCoulombFriction) {
  // fc / (Kg Km) = 3.23 A > imax = 3 A with Table 1 and eta = 1.
  const Parameters<double> p = Parameters<double>::table1();
  const MinTime<double> mt =
      min_time_rest_to_rest(p, 0.0, 0.06, Limits<double>::amplifier(Amplifier<double>{}));
  EXPECT_EQ(mt.status.result, Result::InfeasibleInRange);
  EXPECT_EQ(mt.limiting, Quantity::Current);
}

TEST(MinTime, StaticViolationAtAnEndpointIsReportedAsSuch) {
  // Holding y = 1.2 rad deflects the joint by m g h sin(1.2)/Ks = 0.137 rad.
  Limits<double> lim{};
  lim.deflection = 0.1;
  const MinTime<double> mt = min_time_rest_to_rest(Parameters<double>::table1(), 0.0, 1.2, lim);
  EXPECT_EQ(mt.status.result, Result::InfeasibleAtBoundary);
  EXPECT_EQ(mt.limiting, Quantity::Deflection);
  EXPECT_NEAR(mt.ratio, 0.403 * 9.81 * 0.06 * std::sin(1.2) / 1.61 / 0.1, 1e-9);
}

TEST(MinTime, InvalidInputsAreRejected) {
  const Parameters<double> p = Parameters<double>::table1();
  Limits<double> lim{};
  lim.voltage = -1;
  EXPECT_EQ(min_time_rest_to_rest(p, 0.0, 1.0, lim).status.result, Result::InvalidLimits);
  lim.voltage = std::nan("");
  EXPECT_EQ(min_time_rest_to_rest(p, 0.0, 1.0, lim).status.result, Result::InvalidLimits);
  lim.voltage = 15;
  EXPECT_EQ(min_time_rest_to_rest(p, 0.0, std::nan(""), lim).status.result, Result::NonFiniteBoundary);
  Parameters<double> bad = p;
  bad.Ks = 0;
  const Status st = min_time_rest_to_rest(bad, 0.0, 1.0, lim).status;
  EXPECT_EQ(st.result, Result::ParameterNotPositive);
  EXPECT_EQ(st.field, Field::Ks);
  MinTimeOptions opt{};
  opt.ratio = 1;
  EXPECT_EQ(min_time_rest_to_rest(p, 0.0, 1.0, lim, opt).status.result, Result::InvalidOptions);
}

TEST(MinTime, ShorterThanTheSearchRangeIsReportedAsTheRangeStart) {
  // No limits bind: the shortest duration tried is feasible; nothing limits it.
  const MinTime<double> mt = min_time_rest_to_rest(Parameters<double>::table1(), 0.0, 0.01, Limits<double>{});
  ASSERT_TRUE(mt.ok());
  EXPECT_EQ(mt.duration, MinTimeOptions{}.t_min);
  EXPECT_EQ(mt.limiting, Quantity::None);
}

}  // namespace
}  // namespace flatarm
