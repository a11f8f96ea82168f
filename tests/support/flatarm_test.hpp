#pragma once
// Test helpers shared by every test: near-comparisons that are absolute near zero and relative
// elsewhere (and print the difference), per-scalar tolerances, seeded random cases, and an
// independent right-hand side of the plant.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>

#include "flatarm/parameters.hpp"

namespace flatarm::test {

/// |a - b| <= tol * max(1, |a|, |b|): absolute below magnitude 1, relative above.
template <class Scalar>
::testing::AssertionResult near_rel(const char* ea, const char* eb, const char* etol, Scalar a, Scalar b,
                                    Scalar tol) {
  const Scalar scale = std::fmax(Scalar(1), std::fmax(std::fabs(a), std::fabs(b)));
  const Scalar diff = std::fabs(a - b);
  if (diff <= tol * scale) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(17);
  os << ea << " = " << a << " and " << eb << " = " << b << " differ by " << diff << " > " << etol << " * "
     << scale << " = " << tol * scale;
  return ::testing::AssertionFailure() << os.str();
}

#define EXPECT_NEAR_REL(a, b, tol) EXPECT_PRED_FORMAT3(::flatarm::test::near_rel, a, b, tol)
#define ASSERT_NEAR_REL(a, b, tol) ASSERT_PRED_FORMAT3(::flatarm::test::near_rel, a, b, tol)

/// Per-scalar tolerances: float has its own (Sophus-style).
template <class Scalar>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double identity = 1e-10;  ///< algebraic identities, relative
  static constexpr double fd = 1e-6;         ///< central finite differences
  static constexpr double ulp4 = 4 * 2.220446049250313e-16;
};
template <>
struct Tol<float> {
  static constexpr float identity = 2e-4f;
  static constexpr float fd = 5e-2f;
  static constexpr float ulp4 = 4 * 1.1920929e-7f;
};

/// Seeded engine: every random test is reproducible.
inline std::mt19937_64 rng(std::uint64_t salt = 0) { return std::mt19937_64(0x5eed'f1a7'a2a0ull + salt); }

template <class Scalar>
Scalar uniform(std::mt19937_64& g, double lo, double hi) {
  return Scalar(std::uniform_real_distribution<double>(lo, hi)(g));
}

/// Derivatives of the plant state (theta, theta', alpha, alpha') under motor voltage V,
/// written straight from Eq. (3) as a mass-matrix system, independently of the inverse:
///   [JL+Jh JL; JL JL] [theta''; alpha''] = [tau - b theta' - fc sgn(theta') + mgh sin(y);
///                                           -Ks alpha + mgh sin(y)]
///   tau = eta_g eta_m Kg Km (V - Kg Km theta') / Rm
struct PlantDerivatives {
  double theta_dot, theta_ddot, alpha_dot, alpha_ddot;
};

inline PlantDerivatives plant_rhs(const Parameters<double>& p, double theta, double theta_dot, double alpha,
                                  double alpha_dot, double V) {
  const double kt = p.Kg * p.Km;
  const double tau = p.eta_g * p.eta_m * kt * (V - kt * theta_dot) / p.Rm;
  const double grav = p.m * p.g * p.h * std::sin(theta + alpha);
  const double fric = p.b * theta_dot + p.fc * ((theta_dot > 0) - (theta_dot < 0));
  const double r1 = tau - fric + grav;
  const double r2 = -p.Ks * alpha + grav;
  // Solve [a b; b b] [x; z] = [r1; r2] with a = JL + Jh, b = JL (det = Jh JL).
  const double a = p.JL + p.Jh, b = p.JL;
  const double det = a * b - b * b;
  const double x = (b * r1 - b * r2) / det;
  const double z = (a * r2 - b * r1) / det;
  return {theta_dot, x, alpha_dot, z};
}

}  // namespace flatarm::test
