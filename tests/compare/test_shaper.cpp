// ZV / ZVD shapers against their closed form, and their residual vibration on a 2nd-order mode.
#include <gtest/gtest.h>

#include <cmath>

#include "flatarm_test.hpp"
#include "shaper.hpp"

namespace fc = flatarm::compare;

namespace {

double sum(const fc::Shaper& s) {
  double a = 0.0;
  for (const auto& i : s.impulses) a += i.a;
  return a;
}

/// Residual of the impulse train on x'' + 2 zeta w x' + w^2 x = w^2 u, evaluated analytically at a
/// time after the last impulse: the sum of the impulse responses
///   h(t) = w/sqrt(1-zeta^2) e^(-zeta w t) sin(wd t),
/// and its derivative; the amplitude sqrt(x^2 + (x'/wd ...)) is formed from both so that a zero
/// at one instant is a zero of the whole tail.
double tail_amplitude(const fc::Shaper& s, double w, double zeta, double t) {
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  double x = 0.0, v = 0.0;
  for (const auto& i : s.impulses) {
    const double tau = t - i.t;
    const double e = std::exp(-zeta * w * tau);
    x += i.a * w * w / wd * e * std::sin(wd * tau);
    v += i.a * w * w / wd * e * (wd * std::cos(wd * tau) - zeta * w * std::sin(wd * tau));
  }
  return std::hypot(x, v / w);
}

}  // namespace

TEST(Shaper, ZvClosedForm) {
  for (double zeta : {0.0, 0.05, 0.2}) {
    const double f = 2.8;
    const fc::Shaper s = fc::zv(f, zeta);
    const double K = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
    const double Td = 1.0 / (f * std::sqrt(1 - zeta * zeta));
    ASSERT_EQ(s.impulses.size(), 2u);
    EXPECT_NEAR(sum(s), 1.0, 1e-15);
    EXPECT_NEAR(s.impulses[0].t, 0.0, 0.0);
    EXPECT_NEAR(s.impulses[1].t, Td / 2, 1e-15);
    EXPECT_NEAR(s.impulses[0].a, 1 / (1 + K), 1e-15);
    EXPECT_NEAR(s.impulses[1].a, K / (1 + K), 1e-15);
    EXPECT_NEAR(s.duration(), Td / 2, 1e-15);
  }
  // Undamped: two equal halves half a period apart.
  const fc::Shaper s = fc::zv(2.0, 0.0);
  EXPECT_DOUBLE_EQ(s.impulses[0].a, 0.5);
  EXPECT_DOUBLE_EQ(s.impulses[1].t, 0.25);
}

TEST(Shaper, ZvdClosedForm) {
  for (double zeta : {0.0, 0.05, 0.2}) {
    const double f = 2.8;
    const fc::Shaper s = fc::zvd(f, zeta);
    const double K = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
    const double Td = 1.0 / (f * std::sqrt(1 - zeta * zeta));
    const double n = (1 + K) * (1 + K);
    ASSERT_EQ(s.impulses.size(), 3u);
    EXPECT_NEAR(sum(s), 1.0, 1e-15);
    EXPECT_NEAR(s.impulses[1].t, Td / 2, 1e-15);
    EXPECT_NEAR(s.impulses[2].t, Td, 1e-15);
    EXPECT_NEAR(s.impulses[0].a, 1 / n, 1e-15);
    EXPECT_NEAR(s.impulses[1].a, 2 * K / n, 1e-15);
    EXPECT_NEAR(s.impulses[2].a, K * K / n, 1e-15);
  }
  const fc::Shaper s = fc::zvd(2.0, 0.0);
  EXPECT_DOUBLE_EQ(s.impulses[1].a, 0.5);
  EXPECT_DOUBLE_EQ(s.impulses[2].t, 0.5);
}

TEST(Shaper, RejectsBadMode) {
  EXPECT_THROW(fc::zv(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(fc::zvd(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(fc::zv(1.0, -0.1), std::invalid_argument);
}

TEST(Shaper, ZeroResidualAtDesignMode) {
  for (double zeta : {0.0, 0.1}) {
    const double f = 2.8, w = 2 * M_PI * f;
    for (const fc::Shaper& s : {fc::zv(f, zeta), fc::zvd(f, zeta)}) {
      const double unshaped = tail_amplitude(fc::unshaped(), w, zeta, s.duration() + 0.123);
      EXPECT_GT(unshaped, 1.0);  // the unshaped impulse rings with amplitude ~w
      for (double t : {0.0, 0.037, 0.5})
        EXPECT_LE(tail_amplitude(s, w, zeta, s.duration() + t), 1e-12 * unshaped) << zeta << " " << t;
      EXPECT_LE(fc::residual_ratio(s, w, zeta), 1e-13);
    }
    EXPECT_NEAR(fc::residual_ratio(fc::unshaped(), w, zeta), 1.0, 1e-15);
  }
}

TEST(Shaper, ZvdIsLessSensitiveToFrequencyError) {
  // Undamped mode 10 % off: ZV leaves |cos(pi/2 * 1.1)| = 0.156, ZVD its square.
  const double f = 2.8, w = 2 * M_PI * f * 1.1;
  const double zv = fc::residual_ratio(fc::zv(f, 0.0), w, 0.0);
  const double zvd = fc::residual_ratio(fc::zvd(f, 0.0), w, 0.0);
  EXPECT_NEAR(zv, std::fabs(std::cos(M_PI / 2 * 1.1)), 1e-14);
  EXPECT_NEAR(zvd, zv * zv, 1e-14);
}
