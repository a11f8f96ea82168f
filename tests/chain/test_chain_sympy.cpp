// tau_L, tau_L', tau_L'' of a planar two-link arm: the Taylor Newton-Euler pass against the
// closed form SymPy derives by Lagrange's equations (tools/derivation/chain2.py).

#include <cmath>

#include "flatarm/chain/model.hpp"
#include "flatarm_test.hpp"
#include "sympy_two_link.hpp"

namespace flatarm {
namespace {

template <class S>
chain::ChainDescription<S, 2> planar(const test::TwoLinkArm& a) {
  chain::ChainDescription<S, 2> d{};
  d.links[0].mass = S(a.m1);
  d.links[0].com = chain::Vec3<S>(S(a.c1), S(0), S(0));
  d.links[0].inertia = chain::Vec3<S>(S(0.01), S(0.02), S(a.I1)).asDiagonal();
  d.joints[1].origin_p = chain::Vec3<S>(S(a.l1), S(0), S(0));
  d.links[1].mass = S(a.m2);
  d.links[1].com = chain::Vec3<S>(S(a.c2), S(0), S(0));
  d.links[1].inertia = chain::Vec3<S>(S(0.03), S(0.01), S(a.I2)).asDiagonal();
  d.gravity = chain::Vec3<S>(S(0), S(-a.g), S(0));
  return d;
}

template <class S>
class ChainSympy : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(ChainSympy, Scalars);

TYPED_TEST(ChainSympy, LoadTorqueAndTwoDerivatives) {
  using S = TypeParam;
  // Relative to the largest torque of the case: 1e-12 in double, float's round-off in float.
  const double tol = std::is_same_v<S, double> ? 1e-12 : 2e-5;
  auto g = test::rng(21);
  for (int trial = 0; trial < 300; ++trial) {
    const test::TwoLinkArm a{test::uniform<double>(g, 0.2, 3),      test::uniform<double>(g, 0.1, 2),
                             test::uniform<double>(g, 0.05, 0.4),   test::uniform<double>(g, 0.05, 0.3),
                             test::uniform<double>(g, 0.2, 0.6),    test::uniform<double>(g, 0.001, 0.05),
                             test::uniform<double>(g, 0.001, 0.05), 9.81};
    double y[2][5];
    JointJets<S, 2> jets{};
    for (int j = 0; j < 2; ++j)
      for (int r = 0; r < 5; ++r) {
        const double hi = r == 0 ? 3.2 : 3.0 * std::pow(4.0, r);
        jets[j][r] = test::uniform<S>(g, -hi, hi);
        y[j][r] = double(jets[j][r]);  // both sides see the same (rounded) inputs
      }
    double ref[3][2];
    test::sympy_two_link(a, y, ref);
    const auto md = chain::ChainModel<S, 2>::from(planar<S>(a));
    std::array<std::array<S, 3>, 2> got{};
    md.load_torque(jets, got);
    for (int r = 0; r < 3; ++r) {
      const double scale = std::fmax(std::fabs(ref[r][0]), std::fabs(ref[r][1]));
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(double(got[j][r]), ref[r][j], tol * scale)
            << "d^" << r << " tau_" << j << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace flatarm
