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
/// trajectory, at least 1): the batch uses Horner where the sample uses Estrin, and Eigen's
/// float sin/cos, so the rows agree to a few ulp of the column's size.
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
