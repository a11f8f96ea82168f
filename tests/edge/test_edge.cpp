// Numerical edge cases, float and double: very long moves (1e5 s), moves that start late
// (t1 = 1e5 s, where float time has a 7.8 ms resolution), very short moves (1 ms), and large
// moves (several rad, where sin and cos of y matter). The float bounds tested here are the ones
// documented in docs/hardening.md ("Float precision").

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <type_traits>
#include <utility>

#include "flatarm/flatarm.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

template <class S>
class Edge : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Edge, Scalars);

template <class S>
constexpr bool is_float = std::is_same_v<S, float>;

constexpr double kPi = 3.14159265358979323846;
/// Peak of p'(delta) for the rest-to-rest polynomial of Eq. (17): 630 / 256 at delta = 1/2.
constexpr double kPeakSlope = 630.0 / 256.0;

template <class S>
Generator<S> rest_to_rest(S y1, S y2, S t1, S t2) {
  Generator<S> g;
  const Status st = g.plan_rest_to_rest(Parameters<S>::table1(), y1, y2, t1, t2);
  EXPECT_TRUE(st.ok()) << describe(st.result);
  return g;
}

template <class S>
bool all_finite(const Sample<S>& s) {
  for (S v : s.y)
    if (!std::isfinite(v)) return false;
  return std::isfinite(s.x.theta) && std::isfinite(s.x.alpha) && std::isfinite(s.x.torque) &&
         std::isfinite(s.x.voltage) && std::isfinite(s.x.current);
}

// T = 1e5 s: derivatives of order r shrink as T^-r (y'''' ~ 1e-22 rad/s^4) and nothing
// underflows to garbage; mid-move the arm is quasi-static, so the voltage is the one that holds
// it against gravity plus the Coulomb and viscous friction of the slow forward motion.
TYPED_TEST(Edge, VeryLongMoveIsQuasiStatic) {
  using S = TypeParam;
  const S T = S(1e5);
  const Generator<S> g = rest_to_rest(S(0), S(0.06), S(0), T);
  Sample<S> s{};
  ASSERT_EQ(g.sample(T / S(2), s), Phase::Moving);
  ASSERT_TRUE(all_finite(s));
  EXPECT_NEAR_REL(s.y[0], S(0.03), test::Tol<S>::identity);
  EXPECT_NEAR_REL(s.y[1] * T, S(0.06 * kPeakSlope), test::Tol<S>::identity);
  const auto p = Parameters<double>::table1();
  const double mgh = p.m * p.g * p.h, y = 0.03, yd = 0.06 * kPeakSlope / 1e5;
  // theta' = y' - alpha' with alpha' = mgh cos(y) y'/Ks (the JL y''' part is ~1e-16 rad/s).
  const double td = yd * (1 - mgh * std::cos(y) / p.Ks);
  const double torque = -mgh * std::sin(y) + p.fc + p.b * td;  // Jh theta'' ~ 1e-16 N m
  const double volts = p.Rm * torque / (p.Kg * p.Km) + p.Kg * p.Km * td;
  EXPECT_NEAR_REL(double(s.x.torque), torque, is_float<S> ? 1e-5 : 1e-9);
  EXPECT_NEAR_REL(double(s.x.voltage), volts, is_float<S> ? 1e-5 : 1e-9);
  EXPECT_GT(s.x.theta_dot, S(0));  // the Coulomb term is on: the sign survived 1e-6 rad/s
}

// t1 = 1e5 s, a 1 s move sampled at 1 kHz. In double the absolute time costs nothing
// (ulp(1e5) = 1.5e-11 s). In float ulp(1e5) = 2^-7 s = 7.8 ms: the 1001 sample times collapse
// to 129 distinct floats and y is a staircase, off by up to y'max * ulp/2 = 5.8e-4 rad. Planned
// in time relative to the move (t1 = 0) the same float generator is exact to 1e-6 rad.
TYPED_TEST(Edge, LateStartTimeResolution) {
  using S = TypeParam;
  const double t1 = 1e5;
  const Generator<S> late = rest_to_rest(S(0), S(0.06), S(t1), S(t1 + 1));
  const Generator<S> rel = rest_to_rest(S(0), S(0.06), S(0), S(1));
  const Generator<double> exact = rest_to_rest(0.0, 0.06, 0.0, 1.0);
  std::set<S> times;
  double err_late = 0, err_rel = 0;
  Sample<S> s{};
  Sample<double> ref{};
  for (int k = 0; k <= 1000; ++k) {
    const double dt = k / 1000.0;
    const S t = S(t1 + dt);  // the time a float control loop would pass
    times.insert(t);
    exact.sample(dt, ref);
    late.sample(t, s);
    err_late = std::fmax(err_late, std::fabs(double(s.y[0]) - ref.y[0]));
    rel.sample(S(dt), s);
    err_rel = std::fmax(err_rel, std::fabs(double(s.y[0]) - ref.y[0]));
  }
  const double ulp_t = double(std::nextafter(S(t1), S(2 * t1))) - t1;
  const double bound = 0.06 * kPeakSlope * ulp_t / 2;  // y'max * (time rounding <= ulp/2)
  if constexpr (is_float<S>) {
    EXPECT_EQ(ulp_t, 1.0 / 128);
    EXPECT_EQ(times.size(), 129u);
    EXPECT_GT(err_late, 1e-4);  // visible: the documented staircase is really there
    EXPECT_LE(err_late, bound * 1.01 + 1e-6);
  } else {
    EXPECT_EQ(times.size(), 1001u);
    EXPECT_LE(err_late, 1e-9);
  }
  EXPECT_LE(err_rel, is_float<S> ? 1e-6 : 1e-14);
}

// T = 1 ms: y'''' ~ 1e13 rad/s^4 and the voltage ~ 3e8 V (physically absurd, numerically
// sound). The voltage is a T^-4 + b T^-3 + ..., with a = Rm/(Kg Km) Jh JL/Ks (y2 - y1) p''''(delta)
// from the inertias acting on JL y''''/Ks; Richardson on T = 1 ms and 0.5 ms removes b and must
// give that a, computed here from the closed-form Eq. (17), to 1%. Float agrees with double
// to 1e-4 relative.
TYPED_TEST(Edge, VeryShortMoveLeadingTermMatchesEq17) {
  using S = TypeParam;
  const double delta = 0.15, dist = 0.06;
  auto volts = [&](double T) {
    const Generator<S> g = rest_to_rest(S(0), S(dist), S(0), S(T));
    Sample<S> s{};
    EXPECT_EQ(g.sample(S(delta * T), s), Phase::Moving);
    EXPECT_TRUE(all_finite(s));
    return double(s.x.voltage);
  };
  const double T1 = 1e-3, T2 = 0.5e-3;
  const double v1 = volts(T1), v2 = volts(T2);
  EXPECT_GT(std::fabs(v1), 1e6);
  const double f1 = v1 * std::pow(T1, 4), f2 = v2 * std::pow(T2, 4);
  const double a_richardson = 2 * f2 - f1;  // f(T) = a + b T + O(T^2)
  const double d = delta;
  const double p4 = 15120 * d - 151200 * d * d + 453600 * std::pow(d, 3) - 529200 * std::pow(d, 4) +
                    211680 * std::pow(d, 5);  // d^4/d delta^4 of Eq. (17)'s polynomial
  const auto p = Parameters<double>::table1();
  const double a = p.Rm / (p.Kg * p.Km) * p.Jh * p.JL / p.Ks * dist * p4;
  EXPECT_NEAR(a_richardson, a, 0.01 * std::fabs(a));
  const Generator<double> dbl = rest_to_rest(0.0, dist, 0.0, T1);
  Sample<double> ref{};
  dbl.sample(delta * T1, ref);
  EXPECT_NEAR(v1, ref.x.voltage, (is_float<S> ? 1e-4 : 1e-12) * std::fabs(v1));
  // The ends are still held exactly, at rest.
  const Generator<S> g = rest_to_rest(S(0), S(0.06), S(0), S(1e-3));
  Sample<S> end{};
  EXPECT_EQ(g.sample(S(2e-3), end), Phase::After);
  EXPECT_EQ(end.y[0], S(0.06));
  for (int r = 1; r <= 4; ++r) EXPECT_EQ(end.y[r], S(0)) << "r = " << r;
}

// 0 -> 3 pi (one and a half turns) and -2 -> 5 rad: gravity changes sign several times. The
// double inverse satisfies the plant equations (test::plant_rhs, written independently) at
// every sample; float follows double within float's resolution of y (|y| <= 9.4: 1e-6 rad).
TYPED_TEST(Edge, LargeMovesSatisfyThePlant) {
  using S = TypeParam;
  const auto p = Parameters<double>::table1();
  for (const auto& [y1, y2] : {std::pair{0.0, 3 * kPi}, std::pair{-2.0, 5.0}}) {
    SCOPED_TRACE(::testing::Message() << y1 << " -> " << y2);
    const Generator<S> g = rest_to_rest(S(y1), S(y2), S(0), S(2));
    const Generator<double> d = rest_to_rest(y1, y2, 0.0, 2.0);
    Sample<S> s{};
    Sample<double> ref{};
    for (int k = 0; k <= 200; ++k) {
      const double t = k / 100.0;
      g.sample(S(t), s);
      d.sample(t, ref);
      ASSERT_TRUE(all_finite(s));
      const auto& x = ref.x;
      const auto f = test::plant_rhs(p, x.theta, x.theta_dot, x.alpha, x.alpha_dot, x.voltage);
      EXPECT_NEAR_REL(f.theta_ddot, x.theta_ddot, 1e-9) << "t = " << t;
      EXPECT_NEAR_REL(f.alpha_ddot, x.alpha_ddot, 1e-9) << "t = " << t;
      const double tol = is_float<S> ? 2e-6 : 1e-13;
      EXPECT_NEAR(double(s.y[0]), ref.y[0], tol * 10) << "t = " << t;
      EXPECT_NEAR(double(s.x.alpha), x.alpha, tol) << "t = " << t;
      EXPECT_NEAR_REL(double(s.x.voltage), x.voltage, is_float<S> ? 1e-4 : 1e-10) << "t = " << t;
    }
  }
}

// At y = pi/2 (horizontal) gravity's moment is largest: at rest the joint deflects by
// mgh/Ks = -0.147 rad and the motor holds it with V = Rm (-mgh)/(Kg Km) = 1.149 V. At y = pi
// (straight up, sin = 0 to within the rounding of pi) both vanish.
TYPED_TEST(Edge, StaticHoldWhereSinMatters) {
  using S = TypeParam;
  const auto p = Parameters<double>::table1();
  const double mgh = p.m * p.g * p.h;
  const double tol = is_float<S> ? 1e-6 : 1e-14;
  Sample<S> s{};
  rest_to_rest(S(0), S(kPi / 2), S(0), S(1)).sample(S(5), s);
  EXPECT_EQ(s.phase, Phase::After);
  EXPECT_NEAR(double(s.x.alpha), mgh / p.Ks, tol);
  EXPECT_NEAR(double(s.x.voltage), p.Rm * (-mgh) / (p.Kg * p.Km), tol * 10);
  EXPECT_NEAR(double(s.x.voltage), 1.1487, 1e-4);
  rest_to_rest(S(0), S(kPi), S(0), S(1)).sample(S(5), s);
  EXPECT_NEAR(double(s.x.alpha), 0.0, tol);
  EXPECT_NEAR(double(s.x.voltage), 0.0, tol * 10);
}

}  // namespace
}  // namespace flatarm
