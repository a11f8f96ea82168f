// Batch evaluation: every row equals Generator::sample at that time to round-off (float and
// double, whole moves with holds, arbitrary boundary conditions, unsorted and non-finite
// times, sizes that leave partial blocks), and evaluate_batch allocates nothing.

// Eigen's heap check, made to count instead of abort and to work with NDEBUG as well.
#define EIGEN_RUNTIME_NO_MALLOC
namespace flatarm::test {
inline int eigen_assert_failures = 0;
}
#define eigen_assert(x)                                                  \
  do {                                                                   \
    if (!static_cast<bool>(x)) ++::flatarm::test::eigen_assert_failures; \
  } while (false)

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "flatarm/batch.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

template <class Scalar>
class BatchTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(BatchTest, Scalars);

template <class S>
using Times = Eigen::Array<S, Eigen::Dynamic, 1>;

template <class S>
std::array<S, kBatchColumns> row_of(const Sample<S>& s) {
  return {s.y[0],    s.y[1],        s.y[2],         s.y[3],         s.y[4],     s.x.theta,   s.x.theta_dot,
          s.x.alpha, s.x.alpha_dot, s.x.theta_ddot, s.x.alpha_ddot, s.x.torque, s.x.current, s.x.voltage};
}

/// Relative tolerance against each column's own scale (its largest magnitude over the
/// trajectory, at least 1): the batch uses Horner (with fused multiply-adds in its AVX paths)
/// where the sample uses Estrin, and vectorised sin/cos, so the rows agree to a few ulp of the
/// column's size.
template <class S>
constexpr S kTol = std::is_same<S, double>::value ? S(1e-12) : S(2e-5);

/// Compares every row with the per-sample result. Rows where theta' is within round-off of
/// zero may legitimately see the Coulomb term's sign differ; there only theta' itself is
/// checked (to be near zero) and the rows are counted.
template <class S>
int expect_rows_match(const Generator<S>& gen, const Times<S>& t, const BatchTable<S>& out) {
  std::vector<std::array<S, kBatchColumns>> ref(static_cast<std::size_t>(t.size()));
  std::array<S, kBatchColumns> scale{};
  scale.fill(S(1));
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    Sample<S> s;
    gen.sample(t[i], s);
    ref[static_cast<std::size_t>(i)] = row_of(s);
    for (int c = 0; c < kBatchColumns; ++c)
      scale[c] = std::max(scale[c], std::fabs(ref[static_cast<std::size_t>(i)][c]));
  }
  const int td = static_cast<int>(BatchColumn::theta_dot);
  const int torque = static_cast<int>(BatchColumn::torque);
  int sign_flips = 0;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const auto& r = ref[static_cast<std::size_t>(i)];
    const bool flip = sgn(r[td]) != sgn(out(i, td));
    if (flip) {
      ++sign_flips;
      EXPECT_LE(std::fabs(r[td]), kTol<S> * scale[td]) << "row " << i << " t = " << t[i];
    }
    for (int c = 0; c < kBatchColumns; ++c) {
      if (flip && c >= torque) continue;
      EXPECT_LE(std::fabs(out(i, c) - r[c]), kTol<S> * scale[c])
          << "row " << i << " t = " << t[i] << " column " << c << ": batch " << out(i, c) << " sample "
          << r[c];
    }
  }
  return sign_flips;
}

TYPED_TEST(BatchTest, PaperMoveWithHoldsEqualsPerSample) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  // -0.2 .. 1.2 s: the hold before, both halves of the move, the hold after; 3001 rows leave a
  // partial block and blocks that straddle t1, the midpoint and t2.
  const Times<S> t = Times<S>::LinSpaced(3001, S(-0.2), S(1.2));
  BatchTable<S> out(t.size(), kBatchColumns);
  EXPECT_EQ(evaluate_batch(gen, t, out), t.size());
  EXPECT_EQ(expect_rows_match(gen, t, out), 0);
  // Spot values: at rest at both ends.
  EXPECT_EQ(out(0, static_cast<int>(BatchColumn::voltage)), S(0));
  EXPECT_EQ(out(t.size() - 1, static_cast<int>(BatchColumn::y)), S(0.06));
}

TYPED_TEST(BatchTest, ArbitraryBoundaryConditionsEqualPerSample) {
  using S = TypeParam;
  auto g = test::rng(7);
  int flips = 0, rows = 0;
  for (int trial = 0; trial < 20; ++trial) {
    BoundaryJet<S, 4> from{}, to{};
    for (int r = 0; r <= 4; ++r) {
      from[r] = test::uniform<S>(g, -1, 1);
      to[r] = test::uniform<S>(g, -1, 1);
    }
    const S t1 = test::uniform<S>(g, -2, 2), T = test::uniform<S>(g, 0.3, 3);
    Generator<S> gen;
    ASSERT_TRUE(gen.plan(Parameters<S>::table1(), from, to, t1, t1 + T).ok());
    const Times<S> t = Times<S>::LinSpaced(1000 + trial, t1 - S(0.1) * T, t1 + S(1.1) * T);
    BatchTable<S> out(t.size(), kBatchColumns);
    ASSERT_EQ(evaluate_batch(gen, t, out), t.size());
    flips += expect_rows_match(gen, t, out);
    rows += static_cast<int>(t.size());
  }
  // theta' crosses zero in these moves, but a row within round-off of a crossing is rare.
  EXPECT_LE(flips, rows / 1000);
}

TYPED_TEST(BatchTest, UnsortedAndNonFiniteTimesEqualPerSample) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0.1), S(-0.3), S(0.5), S(2)).ok());
  auto g = test::rng(11);
  Times<S> t(777);
  for (Eigen::Index i = 0; i < t.size(); ++i) t[i] = test::uniform<S>(g, 0, 2.5);
  t[3] = std::numeric_limits<S>::quiet_NaN();
  t[100] = std::numeric_limits<S>::infinity();
  t[101] = -std::numeric_limits<S>::infinity();
  BatchTable<S> out(t.size(), kBatchColumns);
  ASSERT_EQ(evaluate_batch(gen, t, out), t.size());
  EXPECT_EQ(expect_rows_match(gen, t, out), 0);
  EXPECT_TRUE(out.allFinite());
}

TYPED_TEST(BatchTest, WritesOnlyTheRowsBothSidesHave) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  // A caller-owned static buffer, mapped: 40 rows of a 50-row block.
  static S buffer[50 * kBatchColumns];
  std::fill(std::begin(buffer), std::end(buffer), S(-7));
  Eigen::Map<BatchTable<S>> whole(buffer, 50, kBatchColumns);
  const Times<S> t = Times<S>::LinSpaced(100, S(0), S(1));
  EXPECT_EQ(evaluate_batch(gen, t, whole.topRows(40)), 40);
  EXPECT_EQ(whole.bottomRows(10).minCoeff(), S(-7));
  EXPECT_EQ(whole.bottomRows(10).maxCoeff(), S(-7));
  Sample<S> s;
  gen.sample(t[39], s);
  EXPECT_NEAR_REL(whole(39, static_cast<int>(BatchColumn::voltage)), s.x.voltage,
                  S(100) * test::Tol<S>::ulp4);
}

/// ulp of the Scalar nearest to v (v in double or long double).
template <class S, class R>
R ulp_at(R v) {
  const S a = std::fabs(S(v));
  return R(std::nextafter(a, std::numeric_limits<S>::infinity())) - R(a);
}

// The batch's sin/cos against a higher-precision reference (long double for double, double
// for float): SLEEF's u10 versions are within 1 ulp; without SLEEF double calls the C
// library and float uses Eigen's, stated here to 4 ulp.
TYPED_TEST(BatchTest, BlockSinCosIsWithinItsStatedUlp) {
  using S = TypeParam;
  using R = typename std::conditional<std::is_same<S, double>::value, long double, double>::type;
  constexpr int B = detail::kBatchBlock<S>;
  using Block = Eigen::Array<S, B, 1>;
#if defined(FLATARM_USE_SLEEF)
  const R tol_ulp = 1;
#else
  const R tol_ulp = 4;
#endif
  auto g = test::rng(21);
  R worst = 0;
  for (int blk = 0; blk < 2000; ++blk) {
    Block y, s, c;
    for (int k = 0; k < B; ++k) y[k] = test::uniform<S>(g, -4, 4) * (blk % 3 == 0 ? S(0.01) : S(1));
    if (blk == 0)
      y[0] = S(0), y[1] = S(-0.0), y[2] = std::numeric_limits<S>::min(), y[3] = S(1.5707963267948966);
    detail::sincos_block<S, B>(y, s, c);
    for (int k = 0; k < B; ++k) {
      const R rs = std::sin(R(y[k])), rc = std::cos(R(y[k]));
      const R es = std::fabs(R(s[k]) - rs) / ulp_at<S>(rs), ec = std::fabs(R(c[k]) - rc) / ulp_at<S>(rc);
      EXPECT_LE(es, tol_ulp) << "sin(" << y[k] << ")";
      EXPECT_LE(ec, tol_ulp) << "cos(" << y[k] << ")";
      worst = std::max(worst, std::max(es, ec));
    }
  }
  EXPECT_GT(worst, R(0));  // the reference is more precise: some rounding shows
}

#if defined(FLATARM_BATCH_AVX2)
/// Every vector path the build has, called directly on blocks from both halves of a move,
/// row for row against Generator::sample (the dispatcher picks only the CPU's best).
template <class S, class Kernel>
void expect_simd_blocks_match(Kernel kernel) {
  constexpr int B = detail::kBatchBlock<S>;
  using Poly = BoundaryPolynomial<S, 4>;
  auto g = test::rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    BoundaryJet<S, 4> from{}, to{};
    for (int r = 0; r <= 4; ++r) {
      from[r] = test::uniform<S>(g, -1, 1);
      to[r] = test::uniform<S>(g, -1, 1);
    }
    if (trial == 0) from = at_rest<S>(S(0)), to = at_rest<S>(S(0.06));
    Generator<S> gen;
    const S T = test::uniform<S>(g, 0.3, 3);
    ASSERT_TRUE(gen.plan(Parameters<S>::table1(), from, to, S(0), T).ok());
    for (int half = 0; half < 2; ++half) {
      Times<S> t(B);
      Eigen::Array<S, B, 1> x;
      for (int k = 0; k < B; ++k) {
        x[k] = test::uniform<S>(g, 0, 0.5);
        t[k] = half == 0 ? x[k] * T : T - x[k] * T;
        x[k] = half == 0 ? (t[k] - S(0)) * (S(1) / T) : (T - t[k]) * (S(1) / T);
      }
      BatchTable<S> out(B, kBatchColumns);
      S* const cols[kBatchColumns] = {&out(0, 0),  &out(0, 1),  &out(0, 2),  &out(0, 3), &out(0, 4),
                                      &out(0, 5),  &out(0, 6),  &out(0, 7),  &out(0, 8), &out(0, 9),
                                      &out(0, 10), &out(0, 11), &out(0, 12), &out(0, 13)};
      const Poly& p = gen.polynomial();
      kernel(half == 0 ? detail::BatchAccess::forward(p) : detail::BatchAccess::backward(p), x.data(),
             gen.model(), cols);
      EXPECT_LE(expect_rows_match(gen, t, out), 1);
    }
  }
}

TYPED_TEST(BatchTest, Avx2BlocksEqualPerSample) {
  using S = TypeParam;
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2 + FMA";
  expect_simd_blocks_match<S>(
      [](const auto& tab, const S* x, const Model<S>& md, S* const(&cols)[kBatchColumns]) {
        detail::simd::block_avx2<S, 10, detail::kBatchBlock<S>>(tab, x, md, cols, 0);
      });
}

TYPED_TEST(BatchTest, Avx512BlocksEqualPerSample) {
  using S = TypeParam;
  if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "no AVX-512F";
  expect_simd_blocks_match<S>(
      [](const auto& tab, const S* x, const Model<S>& md, S* const(&cols)[kBatchColumns]) {
        detail::simd::block_avx512<S, 10, detail::kBatchBlock<S>>(tab, x, md, cols, 0);
      });
}
#endif

TYPED_TEST(BatchTest, AllocatesNothing) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  const Eigen::Index n = 10'000;
  const Times<S> t = Times<S>::LinSpaced(n, S(-0.1), S(1.1));
  BatchTable<S> out(n, kBatchColumns);

  test::eigen_assert_failures = 0;
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);
  S sum = 0;
  for (int rep = 0; rep < 3; ++rep) {
    sum += S(evaluate_batch(gen, t, out));
    // An expression as the times (evaluated a block at a time, no temporary).
    sum += S(evaluate_batch(gen, Times<S>::LinSpaced(n, S(0), S(1)), out));
    sum += S(evaluate_batch(gen, t.head(n / 2) * S(2), out.topRows(n / 2)));
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_EQ(test::eigen_assert_failures, 0);
  EXPECT_EQ(sum, S(3 * (2 * n + n / 2)));
  EXPECT_TRUE(out.allFinite());

  // Both detectors work: an Eigen heap array trips the first, a std::vector the second.
  Eigen::internal::set_is_malloc_allowed(false);
  {
    Times<S> heap(n);
    heap.setZero();
    (void)heap;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_GT(test::eigen_assert_failures, 0);
  {
    std::vector<int> v(10);
    (void)v;
  }
  EXPECT_GT(test::allocations() - before, 0);
}

}  // namespace
}  // namespace flatarm
