// cell_bound() is an upper bound: on random moves (rest and non-rest boundaries) no dense sample
// inside a cell exceeds the cell's bound, and the bound is tight on fine cells.

#include <cmath>

#include "flatarm/generator.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

TEST(CellBound, BoundsEverySampleInsideItsCell) {
  auto g = test::rng(11);
  const Model<double> md = Model<double>::from(Parameters<double>::table1());
  double tightest = 0;
  for (int c = 0; c < 40; ++c) {
    BoundaryJet<double, 4> a = at_rest<double, 4>(test::uniform<double>(g, -2, 2));
    BoundaryJet<double, 4> b = at_rest<double, 4>(test::uniform<double>(g, -2, 2));
    if (c % 2 == 1) {  // moving boundaries: Coulomb sign changes inside the move
      for (int k = 1; k <= 4; ++k) {
        a[k] = test::uniform<double>(g, -1, 1) * std::pow(5.0, k);
        b[k] = test::uniform<double>(g, -1, 1) * std::pow(5.0, k);
      }
    }
    const double T = test::uniform<double>(g, 0.1, 2);
    BoundaryPolynomial<double, 4> poly;
    ASSERT_EQ(poly.build(a, b, 0.0, T), Result::Ok);
    const int cells = 64;
    const double r = 0.5 * T / cells;
    for (int i = 0; i < cells; ++i) {
      const double tm = (i + 0.5) * T / cells;
      double d[kCellJet];
      detail::cell_jet<4>(poly.coefficients(), tm / T, 1 / T, d);
      Magnitudes<double> mid{};
      const Magnitudes<double> bound = cell_bound(md, d, r, mid);
      for (int j = 0; j <= 40; ++j) {
        const double t = tm - r + 2 * r * j / 40;
        Jet<double> y{};
        poly.evaluate(t, y);
        MotionState<double> x{};
        inverse(md, y, x);
        const Magnitudes<double> m = magnitudes(x);
        for (int k = 1; k <= kQuantityCount; ++k) {
          const Quantity q = static_cast<Quantity>(k);
          ASSERT_LE(m[q], bound[q] * (1 + 1e-12) + 1e-15) << describe(q) << " case " << c << " cell " << i;
          tightest = std::fmax(tightest, m[q] / bound[q]);
        }
      }
    }
  }
  EXPECT_GT(tightest, 0.9);  // the bound is not vacuous
}

TEST(CellBound, ConvergesToTheSampledPeakAsCellsShrink) {
  const Model<double> md = Model<double>::from(Parameters<double>::table1());
  BoundaryPolynomial<double, 4> poly;
  ASSERT_EQ(poly.build_rest_to_rest(0.0, 1.0, 0.0, 0.5), Result::Ok);
  const Limits<double> lim{15, INFINITY, INFINITY, INFINITY};
  double previous = INFINITY;
  for (int cells : {256, 1024, 4096, 16384}) {
    const DurationCheck c = check_polynomial<4>(md, poly, lim, cells);
    // The bound shrinks towards the sampled peak: excess O(1/cells).
    const double excess = c.bound_ratio / c.sample_ratio - 1;
    EXPECT_GE(excess, 0);
    EXPECT_LT(excess, previous / 3);
    previous = excess;
  }
  EXPECT_LT(previous, 1e-3);
}

}  // namespace
}  // namespace flatarm
