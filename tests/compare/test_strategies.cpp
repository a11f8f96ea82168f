// The strategies on the plant with the exact model: the flatness feed-forward leaves no
// residual vibration, the rigid one does.
#include <gtest/gtest.h>

#include "flatarm_test.hpp"
#include "link_mode.hpp"
#include "study.hpp"

namespace fc = flatarm::compare;
using flatarm::Parameters;

namespace {
const Parameters<double> kP = Parameters<double>::table1();
const fc::Move kPaper{"paper", 0.0, 0.06, 1.0};

fc::Metrics run(fc::StrategyKind k, const fc::Mismatch& mm = {}) {
  const fc::Row r = fc::run_case({k, kPaper, mm}, kP, fc::default_gains(kP), fc::RunOptions{});
  EXPECT_EQ(r.failure, "");
  return r.m;
}
}  // namespace

TEST(CompareStrategies, FlatHasNoResidualRigidDoes) {
  const fc::Metrics flat = run(fc::StrategyKind::Flat);
  const fc::Metrics rigid = run(fc::StrategyKind::Rigid);
  EXPECT_LE(flat.max_error, 1e-9);
  EXPECT_LE(flat.residual, 1e-9);
  EXPECT_LE(flat.offset, 1e-9);
  EXPECT_GE(rigid.residual, 1e4 * std::max(flat.residual, 1e-12));
  EXPECT_GE(rigid.residual, 1e-4);
  EXPECT_EQ(flat.move_time, 1.0);
}

TEST(CompareStrategies, FeedbackIsSilentOnTheExactModel) {
  const fc::Metrics fb = run(fc::StrategyKind::FlatFeedback);
  EXPECT_LE(fb.max_error, 1e-8);
  EXPECT_LE(fb.residual, 1e-8);
}

TEST(CompareStrategies, ShapersLengthenTheMove) {
  const fc::Mode m = fc::clamped_link_mode(kP, 0.06);
  const fc::Strategy zv(fc::StrategyKind::RigidZV, kP, kPaper, fc::default_gains(kP));
  const fc::Strategy zvd(fc::StrategyKind::RigidZVD, kP, kPaper, fc::default_gains(kP));
  EXPECT_NEAR(zv.end_time(), 1.0 + 0.5 / m.f, 1e-12);
  EXPECT_NEAR(zvd.end_time(), 1.0 + 1.0 / m.f, 1e-12);
  // The shaped reference still ends at rest at the target.
  EXPECT_NEAR(zvd.reference(zvd.end_time() + 0.1), 0.06, 1e-15);
}

TEST(CompareStrategies, LinkModeOfTable1) {
  // omega^2 = (Ks - m g h cos y)/JL = (1.61 + 0.403 * 9.81 * 0.06 cos 0.06)/0.0059.
  const fc::Mode m = fc::clamped_link_mode(kP, 0.06);
  EXPECT_NEAR(m.omega * m.omega, (1.61 + 0.403 * 9.81 * 0.06 * std::cos(0.06)) / 0.0059, 1e-9);
  EXPECT_EQ(m.zeta, 0.0);
  // While the motor slips, its viscous and back-emf damping reach the link through the spring.
  const fc::Mode s = fc::slipping_link_mode(kP, 0.06);
  EXPECT_NEAR(s.zeta, 0.141, 0.001);
  EXPECT_NEAR(s.f, 2.853, 0.001);
}

TEST(CompareStrategies, DefaultGainsPlaceTheRigidPoles) {
  const fc::Gains g = fc::default_gains(kP);
  EXPECT_EQ(g.kd, 0.0);
  // Closed loop of the rigid motor model: J s^2 + B s + (Kg Km/Rm) kp with the slow root at
  // half the clamped link mode.
  const double kt = kP.Kg * kP.Km, J = kP.Jh + kP.JL, B = kP.b + kt * kt / kP.Rm;
  const double c = kt * g.kp / kP.Rm;
  const double slow = (B - std::sqrt(B * B - 4 * J * c)) / (2 * J);
  EXPECT_NEAR(slow, fc::clamped_link_mode(kP, 0.0).omega / 2, 1e-9);
  // On the flexible plant the loop keeps most of the link's damping; a stiff loop loses it.
  const double z = fc::closed_loop_link_mode(kP, 0.06, g.kp, g.kd).zeta;
  EXPECT_GT(z, 0.12);
  EXPECT_LT(fc::closed_loop_link_mode(kP, 0.06, 100.0, 0.0).zeta, 0.01);
}

TEST(CompareStrategies, RigidInverseIsTheStiffLimitOfTheFlatOne) {
  // With Ks -> infinity alpha -> 0 and the flatness inverse becomes computed torque for the
  // rigid arm: the two voltages agree to O(1/Ks).
  Parameters<double> stiff = kP;
  stiff.Ks = 1e9;
  flatarm::Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(stiff, 0.0, 1.0, 0.0, 1.0).ok());
  for (double t : {0.1, 0.37, 0.5, 0.81}) {
    flatarm::Sample<double> s;
    g.sample(t, s);
    const double v = fc::rigid_voltage(stiff, {s.y[0], s.y[1], s.y[2]});
    EXPECT_NEAR(v, s.x.voltage, 1e-6) << t;
  }
}

TEST(CompareStrategies, ShapedReferenceDerivativesAreConsistent) {
  flatarm::BoundaryPolynomial<double> poly;
  ASSERT_EQ(poly.build_rest_to_rest(0.0, 0.06, 0.0, 0.5), flatarm::Result::Ok);
  const fc::ShapedReference ref(poly, fc::zvd(2.8, 0.05));
  const double h = 1e-6;
  for (double t : {0.05, 0.2, 0.4, 0.6, 0.8}) {
    const fc::RigidJet j = ref.at(t), a = ref.at(t - h), b = ref.at(t + h);
    EXPECT_NEAR(j.theta_dot, (b.theta - a.theta) / (2 * h), 1e-7) << t;
    EXPECT_NEAR(j.theta_ddot, (b.theta_dot - a.theta_dot) / (2 * h), 1e-5) << t;
  }
  EXPECT_NEAR(ref.at(ref.end_time()).theta, 0.06, 1e-15);
  EXPECT_NEAR(ref.at(ref.end_time()).theta_dot, 0.0, 1e-15);
}
