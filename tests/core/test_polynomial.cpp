// The boundary-value polynomial: Eq. (17), boundary conditions for random cases and orders,
// derivatives against finite differences, both expansions against a naive evaluation.

#include <array>
#include <cmath>

#include "flatarm/polynomial.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

using test::Tol;

template <class Scalar>
class PolynomialTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(PolynomialTest, Scalars);

TYPED_TEST(PolynomialTest, Eq17RestToRestCoefficients) {
  using S = TypeParam;
  BoundaryPolynomial<S> p;
  ASSERT_EQ(p.build_rest_to_rest(S(0), S(0.06), S(0), S(1)), Result::Ok);
  const std::array<S, 10> expected{0, 0, 0, 0, 0, S(7.56), S(-25.2), S(32.4), S(-18.9), S(4.2)};
  for (int k = 0; k < 10; ++k) EXPECT_NEAR_REL(p.coefficients()[k], expected[k], Tol<S>::ulp4) << "k=" << k;
}

TEST(HermiteInverse, IsTheInverseOfTheAppendixMatrix) {
  constexpr int N = 4;
  const auto& inv = detail::kHermiteInverse<N>;
  for (int r = 0; r <= N; ++r)
    for (int c = 0; c <= N; ++c) {
      double s = 0;
      for (int j = 0; j <= N; ++j) s += detail::falling(N + 1 + j, r) * inv.a[j][c];
      EXPECT_NEAR(s, r == c ? 1.0 : 0.0, 1e-12) << r << "," << c;
    }
  // Rest-to-rest of unit height: 126, -420, 540, -315, 70 (the first column).
  EXPECT_EQ(inv.a[0][0], 126.0);
  EXPECT_EQ(inv.a[1][0], -420.0);
  EXPECT_EQ(inv.a[2][0], 540.0);
  EXPECT_EQ(inv.a[3][0], -315.0);
  EXPECT_EQ(inv.a[4][0], 70.0);
}

/// Round-off scale of derivative r: the sum of the magnitudes of its terms.
template <class Scalar, std::size_t M>
double term_magnitude(const std::array<Scalar, M>& c, int r, double T) {
  double s = 0;
  for (int k = r; k < static_cast<int>(M); ++k) s += std::fabs(double(c[k])) * detail::falling(k, r);
  return s / std::pow(T, r);
}

/// Naive reference: sum_k c_k delta^k differentiated r times, with pow (test only).
template <class Scalar, std::size_t M>
double naive_derivative(const std::array<Scalar, M>& c, double delta, int r, double T) {
  double s = 0;
  for (int k = r; k < static_cast<int>(M); ++k)
    s += double(c[k]) * detail::falling(k, r) * std::pow(delta, k - r);
  return s / std::pow(T, r);
}

template <class Scalar, int N>
void check_random_boundaries(int cases, std::uint64_t salt) {
  auto g = test::rng(salt);
  for (int i = 0; i < cases; ++i) {
    BoundaryJet<Scalar, N> a{}, b{};
    for (int r = 0; r <= N; ++r) {
      a[r] = test::uniform<Scalar>(g, -2, 2);
      b[r] = test::uniform<Scalar>(g, -2, 2);
    }
    const Scalar t1 = test::uniform<Scalar>(g, -3, 3);
    const Scalar T = test::uniform<Scalar>(g, 0.2, 4);
    const Scalar t2 = t1 + T;
    BoundaryPolynomial<Scalar, N> p;
    ASSERT_EQ(p.build(a, b, t1, t2), Result::Ok);
    const double Tn = double(t2) - double(t1);
    Jet<Scalar> ja{}, jb{};
    ASSERT_EQ(p.evaluate(t1, ja), Phase::Moving);
    ASSERT_EQ(p.evaluate(t2, jb), Phase::Moving);
    // Round-off bound: a few roundings of the largest term of derivative r (its condition).
    for (int r = 0; r <= N; ++r) {
      const double bound = 64 * std::numeric_limits<Scalar>::epsilon() *
                           std::fmax(term_magnitude(p.coefficients(), r, Tn), 1.0);
      if (r <= kJetOrder) {
        EXPECT_NEAR(double(ja[r]), double(a[r]), bound) << "start r=" << r << " case " << i;
        EXPECT_NEAR(double(jb[r]), double(b[r]), bound) << "end r=" << r << " case " << i;
      }
      // The end conditions again, from the forward coefficients alone (Eq. (15) solved right).
      EXPECT_NEAR(naive_derivative(p.coefficients(), 1.0, r, Tn), double(b[r]), bound)
          << "forward coefficients at t2, r=" << r << " case " << i;
    }
  }
}

TYPED_TEST(PolynomialTest, RandomBoundaryConditionsAreMetForEveryOrder) {
  using S = TypeParam;
  check_random_boundaries<S, 1>(50, 1);
  check_random_boundaries<S, 2>(50, 2);
  check_random_boundaries<S, 3>(50, 3);
  check_random_boundaries<S, 4>(200, 4);
  check_random_boundaries<S, 5>(50, 5);
  check_random_boundaries<S, 6>(50, 6);
}

TYPED_TEST(PolynomialTest, EvaluationMatchesNaiveSumOnBothHalves) {
  using S = TypeParam;
  auto g = test::rng(10);
  for (int i = 0; i < 100; ++i) {
    BoundaryJet<S, 4> a{}, b{};
    for (int r = 0; r <= 4; ++r) {
      a[r] = test::uniform<S>(g, -1, 1);
      b[r] = test::uniform<S>(g, -1, 1);
    }
    const S T = test::uniform<S>(g, 0.5, 2);
    BoundaryPolynomial<S> p;
    ASSERT_EQ(p.build(a, b, S(0), T), Result::Ok);
    for (double delta : {0.0, 0.1, 0.37, 0.5, 0.5000001, 0.63, 0.9, 0.999, 1.0}) {
      Jet<S> j{};
      p.evaluate(S(delta * double(T)), j);
      for (int r = 0; r <= kJetOrder; ++r) {
        const double ref =
            naive_derivative(p.coefficients(), double(S(delta * double(T))) / double(T), r, double(T));
        // Both expansions are solved in S: they agree to a few roundings of the largest term.
        const double bound =
            32 * std::numeric_limits<S>::epsilon() * term_magnitude(p.coefficients(), r, double(T));
        EXPECT_NEAR(double(j[r]), ref, bound) << "delta=" << delta << " r=" << r;
      }
    }
  }
}

TEST(Polynomial, DerivativesMatchCentralFiniteDifferences) {
  auto g = test::rng(20);
  for (int i = 0; i < 50; ++i) {
    BoundaryJet<double, 4> a{}, b{};
    for (int r = 0; r <= 4; ++r) {
      a[r] = test::uniform<double>(g, -1, 1);
      b[r] = test::uniform<double>(g, -1, 1);
    }
    BoundaryPolynomial<double> p;
    ASSERT_EQ(p.build(a, b, 1.0, 2.5), Result::Ok);
    const double t = test::uniform<double>(g, 1.01, 2.49);
    const double h = 1e-5;
    Jet<double> jp{}, jm{}, j{};
    p.evaluate(t, j);
    p.evaluate(t + h, jp);
    p.evaluate(t - h, jm);
    for (int r = 0; r < kJetOrder; ++r) {
      const double fd = (jp[r] - jm[r]) / (2 * h);
      EXPECT_NEAR_REL(fd, j[r + 1], 1e-6) << "r=" << r << " t=" << t;
    }
  }
}

TYPED_TEST(PolynomialTest, HoldsTheBoundaryJetsOutsideTheInterval) {
  using S = TypeParam;
  BoundaryPolynomial<S> p;
  ASSERT_EQ(p.build_rest_to_rest(S(0.2), S(-0.5), S(1), S(3)), Result::Ok);
  Jet<S> j{};
  EXPECT_EQ(p.evaluate(S(0.5), j), Phase::Before);
  EXPECT_EQ(j[0], S(0.2));
  for (int r = 1; r <= kJetOrder; ++r) EXPECT_EQ(j[r], S(0));
  EXPECT_EQ(p.evaluate(S(3.5), j), Phase::After);
  EXPECT_EQ(j[0], S(-0.5));
  for (int r = 1; r <= kJetOrder; ++r) EXPECT_EQ(j[r], S(0)) << r;
  // Exactly at t2 the end expansion reproduces the end jet bit for bit.
  EXPECT_EQ(p.evaluate(S(3), j), Phase::Moving);
  EXPECT_EQ(j[0], S(-0.5));
  EXPECT_EQ(j[1], S(0));
  EXPECT_EQ(p.evaluate(std::numeric_limits<S>::quiet_NaN(), j), Phase::InvalidTime);
  EXPECT_EQ(j[0], S(0.2));
  EXPECT_EQ(p.evaluate(std::numeric_limits<S>::infinity(), j), Phase::InvalidTime);
}

TYPED_TEST(PolynomialTest, RejectsBadIntervalsAndBoundariesAndStaysUnchanged) {
  using S = TypeParam;
  BoundaryPolynomial<S> p;
  ASSERT_EQ(p.build_rest_to_rest(S(0), S(1), S(0), S(2)), Result::Ok);
  const auto before = p.coefficients();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  EXPECT_EQ(p.build_rest_to_rest(S(0), S(1), S(1), S(1)), Result::EmptyInterval);
  EXPECT_EQ(p.build_rest_to_rest(S(0), S(1), S(2), S(1)), Result::EmptyInterval);
  EXPECT_EQ(p.build_rest_to_rest(S(0), S(1), nan, S(1)), Result::NonFiniteTime);
  EXPECT_EQ(p.build_rest_to_rest(S(0), S(1), S(0), inf), Result::NonFiniteTime);
  EXPECT_EQ(p.build_rest_to_rest(nan, S(1), S(0), S(1)), Result::NonFiniteBoundary);
  BoundaryJet<S, 4> a{}, b{};
  b[3] = inf;
  EXPECT_EQ(p.build(a, b, S(0), S(1)), Result::NonFiniteBoundary);
  // Finite inputs whose scaled coefficients overflow are refused too.
  b[3] = std::numeric_limits<S>::max();
  EXPECT_EQ(p.build(a, b, S(0), S(1e6)), Result::NonFiniteBoundary);
  EXPECT_EQ(p.coefficients(), before);
  EXPECT_EQ(p.t2(), S(2));
}

}  // namespace
}  // namespace flatarm
