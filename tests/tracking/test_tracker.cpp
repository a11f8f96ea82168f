// The tracking controller's design and cycle, without the plant: the closed-loop poles against
// an eigenvalue solver on the full-state loop, the discretization against RK4, the filter's
// stability, the exact case (measurement = plan -> feedback 0), the voltage limit, bad
// measurements, no allocation; float and double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "alloc_counter.hpp"
#include "flatarm/generator.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/tracker.hpp"

namespace flatarm {
namespace {

template <class S>
struct TrackerTest : ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(TrackerTest, Scalars);

/// The continuous model of the error written out again here, independently of the design
/// code's matrices: x = (theta, theta', alpha, alpha'), from the two equations of motion.
Eigen::Matrix4d plant_matrix(const Parameters<double>& p, double y, Eigen::Vector4d& B) {
  const double kt = p.eta_g * p.eta_m * p.Kg * p.Km;
  const double c = p.m * p.g * p.h * std::cos(y);
  const double damping = p.b + kt * p.Kg * p.Km / p.Rm;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  // Jh theta'' = (kt/Rm)(V - Kg Km theta') + Ks alpha - b theta'
  A(0, 1) = 1;
  A(1, 1) = -damping / p.Jh;
  A(1, 2) = p.Ks / p.Jh;
  // JL (theta'' + alpha'') = c (theta + alpha) - Ks alpha
  A(2, 3) = 1;
  for (int j = 0; j < 4; ++j) A(3, j) = -A(1, j);
  A(3, 0) += c / p.JL;
  A(3, 2) += (c - p.Ks) / p.JL;
  B = Eigen::Vector4d::Zero();
  B(1) = kt / p.Rm / p.Jh;
  B(3) = -B(1);
  return A;
}

TYPED_TEST(TrackerTest, PlacesThePolesOfTheFullStateLoop) {
  using S = TypeParam;
  const Parameters<double> p = Parameters<double>::table1();
  for (const double y : {0.0, 0.06, 1.0}) {
    TrackerDesign<S> d;
    d.poles = {S(7), S(15), S(20), S(30), S(45)};
    TrackerGains<S> g;
    ASSERT_EQ(design_tracker(Model<S>::from(p.cast<S>()), d, S(y), g), TrackerResult::Ok);
    // Closed loop on (x, integral of y - y*) with dV = -(K x + ki xi), no observer.
    Eigen::Vector4d B;
    const Eigen::Matrix4d A = plant_matrix(p, y, B);
    Eigen::Matrix<double, 5, 5> Acl = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::RowVector4d K;
    for (int j = 0; j < 4; ++j) K(j) = double(g.K(j));
    Acl.topLeftCorner<4, 4>() = A - B * K;
    Acl.block<4, 1>(0, 4) = -B * double(g.ki);
    Acl(4, 0) = 1, Acl(4, 2) = 1;
    Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(Acl);
    std::vector<double> re;
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(es.eigenvalues()(i).imag(), 0.0, sizeof(S) == 8 ? 1e-5 : 0.5) << "y = " << y;
      re.push_back(-es.eigenvalues()(i).real());
    }
    std::sort(re.begin(), re.end());
    const double want[5] = {7, 15, 20, 30, 45};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(re[i], want[i], sizeof(S) == 8 ? 1e-6 * want[i] : 2e-2 * want[i]);
  }
}

TYPED_TEST(TrackerTest, DiscretizationMatchesRungeKutta) {
  using S = TypeParam;
  const Parameters<double> p = Parameters<double>::table1();
  TrackerGains<S> g;
  ASSERT_EQ(design_tracker(Model<S>::from(p.cast<S>()), TrackerDesign<S>{}, S(0.06), g), TrackerResult::Ok);
  // RK4 with 1000 steps over one period on (x, d), 1 V held; d enters the motor equation.
  Eigen::Vector4d B;
  const Eigen::Matrix4d A = plant_matrix(p, 0.06, B);
  auto f = [&](const Eigen::Matrix<double, 5, 1>& x, double v) {
    Eigen::Matrix<double, 5, 1> dx = Eigen::Matrix<double, 5, 1>::Zero();
    dx.head<4>() = A * x.head<4>() + B * v;
    dx(1) += x(4) / p.Jh;
    dx(3) -= x(4) / p.Jh;
    return dx;
  };
  const double T = 1e-3, h = T / 1000;
  for (int col = -1; col < 5; ++col) {
    Eigen::Matrix<double, 5, 1> x = Eigen::Matrix<double, 5, 1>::Zero();
    if (col >= 0) x(col) = 1;
    const double v = col < 0 ? 1.0 : 0.0;
    for (int k = 0; k < 1000; ++k) {
      const auto k1 = f(x, v), k2 = f(x + h / 2 * k1, v), k3 = f(x + h / 2 * k2, v), k4 = f(x + h * k3, v);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    for (int i = 0; i < 5; ++i) {
      const double got = col < 0 ? double(g.Gamma(i)) : double(g.Phi(i, col));
      EXPECT_NEAR(got, x(i), (sizeof(S) == 8 ? 1e-10 : 1e-5) * std::max(1.0, std::fabs(x(i))))
          << "column " << col << " row " << i;
    }
  }
}

TYPED_TEST(TrackerTest, FilterIsStable) {
  using S = TypeParam;
  for (const S counts : {S(0), S(1024), S(4096), S(65536)}) {
    TrackerDesign<S> d;
    d.counts_per_rev = counts;
    TrackerGains<S> g;
    ASSERT_EQ(design_tracker(Model<S>::from(Parameters<S>::table1()), d, S(0.06), g), TrackerResult::Ok);
    Eigen::Matrix<double, 5, 5> Phi;
    Eigen::Matrix<double, 5, 2> L;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) Phi(i, j) = double(g.Phi(i, j));
      L(i, 0) = double(g.L(i, 0)), L(i, 1) = double(g.L(i, 1));
    }
    Eigen::Matrix<double, 2, 5> C = Eigen::Matrix<double, 2, 5>::Zero();
    C(0, 0) = 1, C(1, 2) = 1;
    // Error of the current estimate: e+ = (I - L C) Phi e.
    const Eigen::Matrix<double, 5, 5> F = (Eigen::Matrix<double, 5, 5>::Identity() - L * C) * Phi;
    Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(F);
    for (int i = 0; i < 5; ++i) EXPECT_LT(std::abs(es.eigenvalues()(i)), 1.0 - 1e-4) << "counts " << counts;
  }
}

TYPED_TEST(TrackerTest, RejectsBadDesigns) {
  using S = TypeParam;
  const Model<S> md = Model<S>::from(Parameters<S>::table1());
  TrackerGains<S> g;
  const TrackerGains<S> before = g;
  auto bad = [&](auto edit) {
    TrackerDesign<S> d;
    edit(d);
    return design_tracker(md, d, S(0), g);
  };
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.rate = S(0); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.poles[2] = -S(1); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.poles[0] = std::numeric_limits<S>::quiet_NaN(); }),
            TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.vmax = S(0); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.counts_per_rev = -S(1); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.disturbance_noise = S(0); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.settle_deadband = -S(1); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.settle_corrections = -1; }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.settle_ramp = S(0); }), TrackerResult::InvalidDesign);
  EXPECT_EQ(bad([](TrackerDesign<S>& d) { d.settle_loop = std::numeric_limits<S>::quiet_NaN(); }),
            TrackerResult::InvalidDesign);
  EXPECT_EQ(design_tracker(md, TrackerDesign<S>{}, std::numeric_limits<S>::infinity(), g),
            TrackerResult::InvalidDesign);
  EXPECT_EQ(g.ki, before.ki);  // unchanged on failure
  Tracker<S> t;
  EXPECT_EQ(t.configure(md, TrackerDesign<S>{}, S(0)), TrackerResult::Ok);
  EXPECT_GT(t.gains().ki, S(0));
}

TYPED_TEST(TrackerTest, ExactMeasurementGivesTheFeedforward) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  for (const S counts : {S(0), S(4096)}) {
    TrackerDesign<S> d;
    d.counts_per_rev = counts;
    Tracker<S> t;
    ASSERT_EQ(t.configure(gen.model(), d, S(0.06)), TrackerResult::Ok);
    double worst = 0;
    for (int k = 0; k < 1500; ++k) {
      const S tk = S(k) * S(1e-3);
      Sample<S> at{};
      gen.sample(tk, at);  // the plan's angles at t_k are what an exact plant would read
      TrackerOutput<S> out;
      track(gen, t, tk, at.x.theta, at.x.alpha, out);
      Sample<S> hold{};
      sample_hold(gen, tk, S(1e-3), hold);
      EXPECT_EQ(out.feedforward, hold.x.voltage);
      worst = std::max(worst, std::fabs(double(out.feedback)));
    }
    // The only difference is the Taylor step from the hold sample back to t_k (O(T^3)).
    EXPECT_LT(worst, sizeof(S) == 8 ? 1e-5 : 2e-2) << "counts " << counts;
  }
}

TYPED_TEST(TrackerTest, ErrorIsCorrectedTowardThePlan) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  Tracker<S> t;
  ASSERT_EQ(t.configure(gen.model(), TrackerDesign<S>{}, S(0.06)), TrackerResult::Ok);
  // The motor reads 5 counts behind the plan mid-move: the loop pushes forward.
  const S q = S(6.283185307179586) / S(4096);
  Sample<S> at{};
  gen.sample(S(0.5), at);
  TrackerOutput<S> out;
  for (int k = 0; k < 20; ++k) track(gen, t, S(0.5), at.x.theta - S(5) * q, at.x.alpha, out);
  EXPECT_GT(out.feedback, S(0));
  EXPECT_LT(out.error, S(0));
}

TYPED_TEST(TrackerTest, StaysWithinTheVoltageLimit) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  TrackerDesign<S> d;
  d.vmax = S(9);
  Tracker<S> t;
  ASSERT_EQ(t.configure(gen.model(), d, S(0.06)), TrackerResult::Ok);
  bool saturated = false;
  for (int k = 0; k < 1000; ++k) {
    const S tk = S(k) * S(1e-3);
    TrackerOutput<S> out;
    // A motor that never moves: the error grows without bound.
    track(gen, t, tk, S(0), S(0), out);
    ASSERT_LE(std::fabs(out.voltage), S(9)) << "t = " << tk;
    saturated = saturated || out.saturated;
    EXPECT_EQ(out.feedback, out.voltage - out.feedforward);
  }
  EXPECT_TRUE(saturated);
}

TYPED_TEST(TrackerTest, NonFiniteMeasurementFallsBackToTheFeedforward) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  Tracker<S> t;
  ASSERT_EQ(t.configure(gen.model(), TrackerDesign<S>{}, S(0.06)), TrackerResult::Ok);
  TrackerOutput<S> out;
  track(gen, t, S(0.3), std::numeric_limits<S>::quiet_NaN(), S(0), out);
  EXPECT_FALSE(out.measured);
  EXPECT_EQ(out.voltage, out.feedforward);
  EXPECT_TRUE(std::isfinite(out.voltage));
  Sample<S> at{};
  gen.sample(S(0.301), at);
  track(gen, t, S(0.301), at.x.theta, at.x.alpha, out);  // the state was not poisoned
  EXPECT_TRUE(out.measured);
  EXPECT_LT(std::fabs(out.feedback), S(1e-2));
}

TYPED_TEST(TrackerTest, CycleDoesNotAllocate) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  Tracker<S> t;
  const long before = test::allocations();
  ASSERT_EQ(t.configure(gen.model(), TrackerDesign<S>{}, S(0.06)), TrackerResult::Ok);
  TrackerOutput<S> out;
  // Through the move and the hold's settling (a reading 2 mrad off after t2).
  for (int k = 0; k < 3000; ++k) track(gen, t, S(k) * S(1e-3), k < 1000 ? S(0) : S(0.002), S(0), out);
  EXPECT_EQ(test::allocations(), before);
}

TYPED_TEST(TrackerTest, SettlingWindowIsALinkPeriodWithMargin) {
  using S = TypeParam;
  const Parameters<double> p = Parameters<double>::table1();
  // The stuck motor's link, written out: JL y'' = m g h cos(y2) y - Ks (y - theta).
  const double w = std::sqrt((p.Ks - p.m * p.g * p.h * std::cos(0.06)) / p.JL);
  Tracker<S> t;
  ASSERT_EQ(t.configure(Model<S>::from(Parameters<S>::table1()), TrackerDesign<S>{}, S(0.06)),
            TrackerResult::Ok);
  EXPECT_EQ(t.gains().settle_window, static_cast<int>(std::round(1.15 * 2 * M_PI / w / 1e-3)));
  EXPECT_NEAR(double(t.gains().settle_link_period), 2 * M_PI / w, 1e-5);
  TrackerDesign<S> exact;
  exact.counts_per_rev = S(0);  // exact angles: no settling
  ASSERT_EQ(t.configure(Model<S>::from(Parameters<S>::table1()), exact, S(0.06)), TrackerResult::Ok);
  EXPECT_EQ(t.gains().settle_window, 0);
}

TYPED_TEST(TrackerTest, SettlingIsBoundedWhenTheMotorNeverMoves) {
  // After t2 the encoders read the motor 3 counts behind the plan and never moving. The hold
  // waits one window, then pushes forward from settle_preload of the voltage past the hold that
  // kept the motor sliding at the end of the move, gives up after a second, tries once more, and
  // then holds for good: settle_corrections pushes.
  using S = TypeParam;
  const Parameters<double> p = Parameters<double>::table1();
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  Tracker<S> t;
  const TrackerDesign<S> d;
  ASSERT_EQ(t.configure(gen.model(), d, S(0.06)), TrackerResult::Ok);
  const double q = 2 * M_PI / 4096, coulomb = p.fc * p.Rm / (p.Kg * p.Km);
  Sample<S> end{};
  gen.sample(S(1), end);
  int pushes = 0, first_push = -1;
  bool pushing = false;
  double first = 0, last_push_end = 0, sliding = 0, hold = 0;
  for (int k = 0; k < 7000; ++k) {
    const S tk = S(k) * S(1e-3);
    Sample<S> at{};
    gen.sample(tk, at);
    const bool after = k > 1000;
    TrackerOutput<S> out;
    track(gen, t, tk, after ? end.x.theta - S(3 * q) : at.x.theta, after ? end.x.alpha : at.x.alpha, out);
    const double push = double(out.voltage - out.feedforward);
    if (k == 999) sliding = double(out.voltage);  // the last period of the move
    if (k == 1000) hold = double(out.feedforward);
    ASSERT_GT(push, after ? -2.0 : -1e-2) << "t = " << tk;  // never backwards
    if (!pushing && push > 3) {
      if (pushes == 0) first_push = k, first = push;
      ++pushes;
    }
    if (pushing && push <= 3) last_push_end = double(tk);
    pushing = push > 3;
  }
  EXPECT_EQ(pushes, d.settle_corrections);
  // One window after t2: the hold sample of k = 1000 is the first past t2 (its midpoint is).
  EXPECT_EQ(first_push, 1000 + t.gains().settle_window - 1);
  // The first push is the preload (waiting for the link's turning point), the ramp follows.
  EXPECT_NEAR(first, double(d.settle_preload) * (sliding - hold), 1e-3);
  EXPECT_NEAR(sliding - hold, coulomb, 0.5);  // the Coulomb voltage, give or take the deceleration
  EXPECT_FALSE(pushing);
  // After t2 = 1 s: two windows, two waits of at most a link period, two 1 s pushes.
  EXPECT_LT(last_push_end, 1 + 2 * (1.15 * double(t.gains().settle_link_period) + 1 + 0.36));
}

TYPED_TEST(TrackerTest, HoldRules) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  const S T = S(1e-3);
  Sample<S> start{}, mid{}, avg{}, a{}, b{}, direct{};
  for (const S tk : {S(0), S(0.25), S(0.999)}) {
    sample_hold(gen, tk, T, start, HoldRule::Start);
    sample_hold(gen, tk, T, mid, HoldRule::Middle);
    sample_hold(gen, tk, T, avg, HoldRule::Average);
    gen.sample(tk, direct);
    EXPECT_EQ(start.x.voltage, direct.x.voltage);
    gen.sample(tk + T / 2, direct);
    EXPECT_EQ(mid.x.voltage, direct.x.voltage);
    EXPECT_EQ(avg.x.theta, mid.x.theta);
    const S d = T / 2 * S(0.57735026918962576451);
    gen.sample(tk + T / 2 - d, a);
    gen.sample(tk + T / 2 + d, b);
    EXPECT_NEAR(avg.x.voltage, (a.x.voltage + b.x.voltage) / 2, sizeof(S) == 8 ? 1e-12 : 1e-5);
  }
  // At t1 the Coulomb term switches on just after t1: the start holds none of it, the middle all.
  sample_hold(gen, S(0), T, start, HoldRule::Start);
  sample_hold(gen, S(0), T, mid, HoldRule::Middle);
  const S fc_volts = gen.model().fc * gen.model().volts_per_nm;
  EXPECT_NEAR(mid.x.voltage - start.x.voltage, fc_volts, S(0.05));
  EXPECT_EQ(sample_hold(gen, S(0), S(0), mid), Phase::InvalidTime);
  EXPECT_EQ(sample_hold(gen, S(0), std::numeric_limits<S>::quiet_NaN(), mid), Phase::InvalidTime);
}

}  // namespace
}  // namespace flatarm
