// The flatness inverse against independent computations: the plant's right-hand side (the
// flatness identity), the paper's Eq. (9) and Eq. (10) with the errata fixed, finite
// differences along a trajectory, and float against double.

#include <cmath>

#include "flatarm/generator.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

using P = Parameters<double>;

Jet<double> random_jet(std::mt19937_64& g) {
  Jet<double> y{};
  y[0] = test::uniform<double>(g, -3.5, 3.5);  // several rad: sin and cos matter
  for (int r = 1; r <= kJetOrder; ++r) y[r] = test::uniform<double>(g, -5, 5) * std::pow(3.0, r - 1);
  return y;
}

P random_params(std::mt19937_64& g) {
  P p;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const FieldInfo& f = kFields[i];
    double& v = field_ref(p, f.field);
    if (f.rule == Rule::Efficiency)
      v = test::uniform<double>(g, 0.5, 1.0);
    else
      v *= test::uniform<double>(g, 0.5, 1.5);
  }
  return p;
}

TEST(FlatnessIdentity, InverseFedToThePlantReproducesTheStateDerivatives) {
  auto g = test::rng(100);
  for (int i = 0; i < 2000; ++i) {
    const P p = (i % 2 == 0) ? P::table1() : random_params(g);
    const Jet<double> y = random_jet(g);
    MotionState<double> x{};
    inverse(Model<double>::from(p), y, x);
    const auto d = test::plant_rhs(p, x.theta, x.theta_dot, x.alpha, x.alpha_dot, x.voltage);
    // theta'' and alpha'' from the plant equal those of the inverse (d/dt of its theta', alpha').
    EXPECT_NEAR_REL(d.theta_ddot, x.theta_ddot, 1e-10) << "case " << i;
    EXPECT_NEAR_REL(d.alpha_ddot, x.alpha_ddot, 1e-10) << "case " << i;
    // The output of the plant is the flat output, and its acceleration is y''.
    EXPECT_NEAR_REL(x.theta + x.alpha, y[0], 1e-12);
    EXPECT_NEAR_REL(d.theta_ddot + d.alpha_ddot, y[2], 1e-10) << "case " << i;
  }
}

TEST(FlatnessIdentity, StatesAlongATrajectoryDifferentiateToEachOther) {
  // theta' from the inverse is d/dt theta, and so on, checked by central differences on a
  // non-rest move that sweeps several radians.
  Generatord gen;
  BoundaryJet<double, 4> a{0.3, 1.0, -2.0, 4.0, 0.5}, b{-2.7, 0.0, 1.0, 0.0, -3.0};
  ASSERT_TRUE(gen.plan(P::table1(), a, b, 0.0, 1.7).ok());
  const double h = 1e-5;
  for (int k = 1; k < 100; ++k) {
    const double t = 1.7 * k / 100.0;
    Sample<double> s{}, sp{}, sm{};
    gen.sample(t, s);
    gen.sample(t + h, sp);
    gen.sample(t - h, sm);
    EXPECT_NEAR_REL((sp.x.theta - sm.x.theta) / (2 * h), s.x.theta_dot, 1e-6) << t;
    EXPECT_NEAR_REL((sp.x.alpha - sm.x.alpha) / (2 * h), s.x.alpha_dot, 1e-6) << t;
    EXPECT_NEAR_REL((sp.x.theta_dot - sm.x.theta_dot) / (2 * h), s.x.theta_ddot, 1e-6) << t;
    EXPECT_NEAR_REL((sp.x.alpha_dot - sm.x.alpha_dot) / (2 * h), s.x.alpha_ddot, 1e-6) << t;
  }
}

TEST(PaperEquations, Eq9WithTheThetaDotSignFixed) {
  auto g = test::rng(101);
  const P p = P::table1();
  const double mgh = p.m * p.g * p.h;
  for (int i = 0; i < 500; ++i) {
    const Jet<double> y = random_jet(g);
    MotionState<double> x{};
    inverse(Model<double>::from(p), y, x);
    EXPECT_NEAR_REL(x.theta, y[0] + (-mgh * std::sin(y[0]) + p.JL * y[2]) / p.Ks, 1e-12);
    // Erratum: the paper prints "+ JL y'''" inside the bracket; it must be "-".
    EXPECT_NEAR_REL(x.theta_dot, y[1] - (y[1] * mgh * std::cos(y[0]) - p.JL * y[3]) / p.Ks, 1e-12);
    EXPECT_NEAR_REL(x.alpha, (mgh * std::sin(y[0]) - p.JL * y[2]) / p.Ks, 1e-12);
    EXPECT_NEAR_REL(x.alpha_dot, (y[1] * mgh * std::cos(y[0]) - p.JL * y[3]) / p.Ks, 1e-12);
  }
}

/// Eq. (10) as printed, with its errata fixed: K_s R_m y'' J_L and y'' zeta2 zeta3 (printed
/// with y'), A1 = b/Jh, A2 = fc/Jh, and the sign argument equal to theta' from Eq. (9) fixed.
double paper_eq10(const P& p, const Jet<double>& y) {
  const double mgh = p.m * p.g * p.h;
  const double z1 = p.Km * p.Km * p.Kg * p.Kg, z2 = mgh * std::cos(y[0]), z3 = p.Jh * p.Rm;
  const double A1 = p.b / p.Jh, A2 = p.fc / p.Jh;
  const double s = std::sin(y[0]);
  const double arg = (y[1] * p.Ks - y[1] * z2 + y[3] * p.JL) / p.Ks;
  const double sg = (arg > 0) - (arg < 0);
  const double bracket = mgh * (-p.Ks * p.Rm * s + s * y[1] * y[1] * z3) + A2 * sg * p.Ks * z3 +
                         A1 * y[3] * p.JL * z3 + A1 * y[1] * p.Ks * z3 + p.Ks * p.Rm * y[2] * p.JL -
                         A1 * y[1] * z2 * z3 + p.Ks * y[2] * z3 + y[4] * p.JL * z3 - y[2] * z2 * z3 +
                         z1 * y[3] * p.JL + z1 * y[1] * p.Ks - z1 * y[1] * z2;
  return bracket / (p.Ks * p.Km * p.Kg);
}

TEST(PaperEquations, Eq10WithErrataFixedEqualsTheVoltage) {
  auto g = test::rng(102);
  for (int i = 0; i < 2000; ++i) {
    P p = (i % 2 == 0) ? P::table1() : random_params(g);
    p.eta_g = p.eta_m = 1;  // the paper has no efficiencies
    const Jet<double> y = random_jet(g);
    MotionState<double> x{};
    inverse(Model<double>::from(p), y, x);
    EXPECT_NEAR_REL(x.voltage, paper_eq10(p, y), 1e-10) << "case " << i;
  }
}

TEST(PaperEquations, AtRestTheMotorHoldsGravityThroughTheSpring) {
  const P p = P::table1();
  for (double y0 : {-2.0, -0.3, 0.0, 0.06, 1.0, 3.0}) {
    MotionState<double> x{};
    inverse(Model<double>::from(p), Jet<double>{y0, 0, 0, 0, 0}, x);
    // Static: Ks alpha = mgh sin y and tau = -Ks alpha; no Coulomb term since sgn(0) = 0.
    EXPECT_NEAR_REL(x.torque, -p.m * p.g * p.h * std::sin(y0), 1e-14);
    EXPECT_EQ(x.theta_dot, 0.0);
    EXPECT_NEAR_REL(x.voltage, p.Rm * x.torque / (p.Kg * p.Km), 1e-14);
  }
}

TEST(FloatAgainstDouble, PaperMoveAgreesAtEveryMillisecond) {
  Generatord gd;
  Generatorf gf;
  ASSERT_TRUE(gd.plan_rest_to_rest(P::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  ASSERT_TRUE(gf.plan_rest_to_rest(Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok());
  for (int k = 0; k <= 1000; ++k) {
    Sample<double> d{};
    Sample<float> f{};
    gd.sample(k / 1000.0, d);
    gf.sample(float(k) / 1000.0f, f);
    // float carries ~7 digits; the voltage is ~8.5 V, the angles ~0.06 rad.
    EXPECT_NEAR(double(f.y[0]), d.y[0], 1e-7) << k;
    EXPECT_NEAR(double(f.x.theta), d.x.theta, 1e-7) << k;
    EXPECT_NEAR(double(f.x.alpha), d.x.alpha, 1e-7) << k;
    EXPECT_NEAR(double(f.x.theta_dot), d.x.theta_dot, 1e-6) << k;
    EXPECT_NEAR(double(f.x.torque), d.x.torque, 1e-5) << k;
    EXPECT_NEAR(double(f.x.voltage), d.x.voltage, 2e-5) << k;
  }
}

TEST(Inverse, SignHasZeroAtZero) {
  EXPECT_EQ(sgn(0.0), 0.0);
  EXPECT_EQ(sgn(-0.0), 0.0);
  EXPECT_EQ(sgn(1e-300), 1.0);
  EXPECT_EQ(sgn(-1e-300), -1.0);
  EXPECT_EQ(sgn(0.0f), 0.0f);
}

}  // namespace
}  // namespace flatarm
