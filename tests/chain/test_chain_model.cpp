// The chain model and generator: tau_L' and tau_L'' against long-double finite differences,
// the flatness identity (states and inputs from the inverse satisfy all 2N equations, with
// KDL's tau_L and finite-difference rates), N = 1 against the single-link Generator, no heap,
// validation naming the joint and key.

#include <cmath>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "chain_test.hpp"
#include "flatarm/chain/generator.hpp"
#include "flatarm/generator.hpp"

namespace flatarm {
namespace {

using LD = long double;

/// q_j(t) = sum_k a_jk t^k / k!, so the jet at t = 0 is a_j.
template <int N>
struct Motion {
  std::array<std::array<LD, 5>, N> a{};
  void at(LD t, std::array<LD, N>& q, std::array<LD, N>& qd, std::array<LD, N>& qdd) const {
    for (int j = 0; j < N; ++j) {
      const auto& c = a[j];
      q[j] = c[0] + t * (c[1] + t * (c[2] / 2 + t * (c[3] / 6 + t * c[4] / 24)));
      qd[j] = c[1] + t * (c[2] + t * (c[3] / 2 + t * c[4] / 6));
      qdd[j] = c[2] + t * (c[3] + t * c[4] / 2);
    }
  }
};

template <int N>
void derivatives_against_finite_differences(const std::string& stem) {
  const urdf::Robot robot = test::load_robot(stem);
  const auto d = urdf::description<N>(robot);
  const auto md = chain::ChainModel<double, N>::from(d);
  const auto mld = chain::ChainModel<LD, N>::from(chain::cast<LD>(d));
  auto g = test::rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Motion<N> m;
    JointJets<double, N> y{};
    for (int j = 0; j < N; ++j)
      for (int r = 0; r < 5; ++r) {
        y[j][r] = test::uniform<double>(g, -1, 1) * std::pow(3.0, r);
        m.a[j][r] = y[j][r];
      }
    std::array<std::array<double, 3>, N> got{};
    md.load_torque(y, got);
    // Five-point stencils in long double: truncation h^4, round-off 1e-19 / h^2.
    const LD h = 1e-3L;
    std::array<std::array<LD, N>, 5> f{};
    for (int k = -2; k <= 2; ++k) {
      std::array<LD, N> q, qd, qdd;
      m.at(LD(k) * h, q, qd, qdd);
      mld.rigid_torque(q, qd, qdd, f[k + 2]);
    }
    for (int j = 0; j < N; ++j) {
      const LD d1 = (f[0][j] - 8 * f[1][j] + 8 * f[3][j] - f[4][j]) / (12 * h);
      const LD d2 = (-f[0][j] + 16 * f[1][j] - 30 * f[2][j] + 16 * f[3][j] - f[4][j]) / (12 * h * h);
      EXPECT_NEAR_REL(got[j][0], double(f[2][j]), 1e-12) << stem << " joint " << j;
      EXPECT_NEAR_REL(got[j][1], double(d1), 1e-8) << stem << " joint " << j;
      EXPECT_NEAR_REL(got[j][2], double(d2), 1e-8) << stem << " joint " << j;
    }
  }
}

TEST(ChainModel, DerivativesTwoLink) { derivatives_against_finite_differences<2>("two_link"); }
TEST(ChainModel, DerivativesSixJoint) { derivatives_against_finite_differences<6>("six_joint"); }

/// The 2N equations on the planned move, with tau_L from KDL (not the Taylor pass) and
/// theta', theta'', alpha' from finite differences of the long-double generator.
template <int N>
void flatness_identity(const std::string& stem, const std::array<double, N>& from,
                       const std::array<double, N>& to, double duration) {
  const urdf::Robot robot = test::load_robot(stem);
  const auto d = urdf::description<N>(robot);
  const KDL::Chain kdl = test::kdl_chain_from_urdf(test::robot_path(stem + ".urdf"));
  chain::ChainGenerator<double, N> gen;
  chain::ChainGenerator<LD, N> gen_ld;
  std::array<LD, N> from_ld{}, to_ld{};
  for (int j = 0; j < N; ++j) {
    from_ld[j] = from[j];
    to_ld[j] = to[j];
  }
  ASSERT_TRUE(gen.plan_rest_to_rest(d, from, to, 0.0, duration).ok());
  ASSERT_TRUE(gen_ld.plan_rest_to_rest(chain::cast<LD>(d), from_ld, to_ld, 0.0L, LD(duration)).ok());
  const LD h = 1e-4L;
  for (int k = 1; k < 40; ++k) {
    const double t = duration * k / 40.0;
    chain::ChainSample<double, N> s{};
    gen.sample(t, s);
    chain::ChainSample<LD, N> sl[5];
    for (int i = -2; i <= 2; ++i) gen_ld.sample(LD(t) + LD(i) * h, sl[i + 2]);
    std::array<double, N> q{}, qd{}, qdd{};
    for (int j = 0; j < N; ++j) {
      q[j] = s.y[j][0];
      qd[j] = s.y[j][1];
      qdd[j] = s.y[j][2];
    }
    const std::array<double, N> tau_L = test::kdl_torque<N>(kdl, robot.gravity, q, qd, qdd);
    for (int j = 0; j < N; ++j) {
      const chain::JointDrive<double>& dr = d.drives[j];
      const MotionState<double>& x = s.x.joints[j];
      auto th = [&](int i) { return sl[i].x.joints[j].theta; };
      auto al = [&](int i) { return sl[i].x.joints[j].alpha; };
      const double th1 = double((th(0) - 8 * th(1) + 8 * th(3) - th(4)) / (12 * h));
      const double th2 = double((-th(0) + 16 * th(1) - 30 * th(2) + 16 * th(3) - th(4)) / (12 * h * h));
      const double al1 = double((al(0) - 8 * al(1) + 8 * al(3) - al(4)) / (12 * h));
      // Link j: tau_L + Ks alpha = 0.
      const double spring = dr.Ks * x.alpha;
      EXPECT_NEAR(tau_L[j] + spring, 0.0, 1e-10 * std::fmax(std::fabs(tau_L[j]), 1e-3))
          << "link " << j << " t " << t;
      // Motor j: Jh theta'' - Ks alpha = tau - b theta' - fc sgn(theta').
      const double sgn = double((th1 > 0) - (th1 < 0));
      const double lhs = dr.Jh * th2 - spring, rhs = x.torque - dr.b * th1 - dr.fc * sgn;
      const double scale =
          std::fabs(dr.Jh * th2) + std::fabs(spring) + std::fabs(x.torque) + std::fabs(dr.b * th1);
      EXPECT_NEAR(lhs, rhs, 1e-10 * scale) << "motor " << j << " t " << t;
      EXPECT_NEAR(x.theta_dot, th1, 1e-10 * (std::fabs(th1) + 1e-3)) << "theta' " << j << " t " << t;
      EXPECT_NEAR(x.alpha_dot, al1, 1e-10 * (std::fabs(al1) + 1e-6)) << "alpha' " << j << " t " << t;
      EXPECT_NEAR(x.theta, q[j] - x.alpha, 1e-15 * (1 + std::fabs(q[j]))) << "alpha = q - theta";
      // Amplifier: tau = eta_g eta_m Kg Km i, V = Rm i + Kg Km theta'.
      EXPECT_NEAR_REL(x.torque, dr.eta_g * dr.eta_m * dr.Kg * dr.Km * x.current, 1e-13);
      EXPECT_NEAR_REL(x.voltage, dr.Rm * x.current + dr.Kg * dr.Km * x.theta_dot, 1e-13);
    }
  }
}

TEST(ChainModel, FlatnessIdentityTwoLink) { flatness_identity<2>("two_link", {0.2, -0.4}, {1.4, 0.9}, 1.5); }
TEST(ChainModel, FlatnessIdentitySixJoint) {
  flatness_identity<6>("six_joint", {0, -1.2, 0.6, -0.9, 0.3, 0}, {1.0, -0.4, 1.3, -1.8, 1.1, 0.7}, 2.0);
}

template <class S>
class ChainSingleLink : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(ChainSingleLink, Scalars);

/// Every output of two samples of the same move, relative to each column's largest value.
template <class S>
void expect_same_plan(const Generator<S>& single, const chain::ChainGenerator<S, 1>& ch, double tol) {
  constexpr int kColumns = 13;
  std::vector<std::array<double, kColumns>> a, b;
  for (int k = -5; k <= 1005; ++k) {
    const S t = S(k) / S(1000);
    Sample<S> s{};
    chain::ChainSample<S, 1> c{};
    single.sample(t, s);
    ch.sample(t, c);
    EXPECT_EQ(s.phase, c.phase);
    const MotionState<S>& x = s.x;
    const MotionState<S>& z = c.x.joints[0];
    a.push_back({double(s.y[0]), double(s.y[1]), double(s.y[2]), double(s.y[3]), double(s.y[4]),
                 double(x.theta), double(x.theta_dot), double(x.alpha), double(x.alpha_dot),
                 double(x.theta_ddot), double(x.torque), double(x.current), double(x.voltage)});
    b.push_back({double(c.y[0][0]), double(c.y[0][1]), double(c.y[0][2]), double(c.y[0][3]),
                 double(c.y[0][4]), double(z.theta), double(z.theta_dot), double(z.alpha),
                 double(z.alpha_dot), double(z.theta_ddot), double(z.torque), double(z.current),
                 double(z.voltage)});
  }
  for (int col = 0; col < kColumns; ++col) {
    double scale = 0;
    for (const auto& row : a) scale = std::fmax(scale, std::fabs(row[col]));
    for (std::size_t k = 0; k < a.size(); ++k)
      ASSERT_NEAR(a[k][col], b[k][col], tol * scale) << "column " << col << " row " << k;
  }
}

TYPED_TEST(ChainSingleLink, ReproducesTheSingleLinkGenerator) {
  using S = TypeParam;
  const double tol = std::is_same_v<S, double> ? 1e-12 : 1e-5;
  const Parameters<S> p = Parameters<S>::table1();
  Generator<S> single;
  chain::ChainGenerator<S, 1> ch;
  ASSERT_TRUE(single.plan_rest_to_rest(p, S(0), S(0.06), S(0), S(1)).ok());
  ASSERT_TRUE(ch.plan_rest_to_rest(chain::single_link(p), {S(0)}, {S(0.06)}, S(0), S(1)).ok());
  expect_same_plan(single, ch, tol);
  // A general boundary, other parameters.
  Parameters<S> p2 = p;
  p2.m = S(0.8);
  p2.h = S(-0.1);
  p2.JL = S(0.02);
  p2.eta_g = S(0.8);
  const BoundaryJet<S, 4> a{S(0.3), S(0.5), S(-1), S(2), S(0)}, b{S(-1.2), S(0), S(0.4), S(0), S(1)};
  ASSERT_TRUE(single.plan(p2, a, b, S(0), S(1)).ok());
  ASSERT_TRUE(ch.plan(chain::single_link(p2), {a}, {b}, S(0), S(1)).ok());
  expect_same_plan(single, ch, tol);
}

TYPED_TEST(ChainSingleLink, PaperArmUrdfReproducesTheSingleLinkGenerator) {
  using S = TypeParam;
  const double tol = std::is_same_v<S, double> ? 1e-12 : 1e-5;
  const urdf::Robot robot = test::load_robot("paper_arm");
  Generator<S> single;
  chain::ChainGenerator<S, 1> ch;
  ASSERT_TRUE(single.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  ASSERT_TRUE(
      ch.plan_rest_to_rest(chain::cast<S>(urdf::description<1>(robot)), {S(0)}, {S(0.06)}, S(0), S(1)).ok());
  expect_same_plan(single, ch, tol);
}

TYPED_TEST(ChainSingleLink, PlanAndSampleNeverAllocate) {
  using S = TypeParam;
  const auto d = chain::cast<S>(urdf::description<6>(test::load_robot("six_joint")));
  chain::ChainGenerator<S, 6> gen;
  chain::ChainSample<S, 6> s{};
  const long before = test::allocations();
  S sum = 0;
  for (int i = 0; i < 20; ++i) {
    (void)gen.plan_rest_to_rest(d, {}, {S(0.1), S(0.2), S(0.3), S(0.4), S(0.5), S(0.6)}, S(0), S(1 + i % 3));
    for (int k = -10; k < 1100; k += 7) {
      gen.sample(S(k) / S(1000), s);
      sum += s.x.joints[2].voltage;
    }
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TYPED_TEST(ChainSingleLink, InvalidDescriptionNamesJointAndKeyAndLeavesThePlanUnchanged) {
  using S = TypeParam;
  const auto good = chain::cast<S>(urdf::description<2>(test::load_robot("two_link")));
  chain::ChainGenerator<S, 2> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(good, {S(0), S(0)}, {S(1), S(1)}, S(0), S(1)).ok());
  auto d = good;
  d.drives[1].Ks = S(0);
  Status st = gen.plan_rest_to_rest(d, {S(0), S(0)}, {S(2), S(2)}, S(0), S(3));
  EXPECT_EQ(st.result, Result::ParameterNotPositive);
  EXPECT_EQ(st.joint, 1);
  EXPECT_EQ(st.field, Field::Ks);
  d = good;
  d.amplifiers[0].imax = std::numeric_limits<S>::quiet_NaN();
  st = gen.plan_rest_to_rest(d, {S(0), S(0)}, {S(2), S(2)}, S(0), S(3));
  EXPECT_EQ(st.joint, 0);
  EXPECT_EQ(st.field, Field::imax);
  d = good;
  d.joints[1].axis.setZero();
  st = gen.plan_rest_to_rest(d, {S(0), S(0)}, {S(2), S(2)}, S(0), S(3));
  EXPECT_EQ(st.result, Result::JointAxisInvalid);
  EXPECT_EQ(st.joint, 1);
  d = good;
  d.links[0].mass = S(-1);
  EXPECT_EQ(gen.plan_rest_to_rest(d, {S(0), S(0)}, {S(2), S(2)}, S(0), S(3)).joint, 0);
  st = gen.plan_rest_to_rest(good, {S(0), std::numeric_limits<S>::infinity()}, {S(2), S(2)}, S(0), S(3));
  EXPECT_EQ(st.result, Result::NonFiniteBoundary);
  EXPECT_EQ(st.joint, 1);
  EXPECT_EQ(gen.plan_rest_to_rest(good, {S(0), S(0)}, {S(2), S(2)}, S(1), S(1)).result,
            Result::EmptyInterval);
  // Unchanged: still the first plan.
  EXPECT_EQ(gen.t_end(), S(1));
  chain::ChainSample<S, 2> s{};
  EXPECT_EQ(gen.sample(S(2), s), Phase::After);
  EXPECT_EQ(s.y[1][0], S(1));
}

}  // namespace
}  // namespace flatarm

namespace flatarm {
namespace {

/// The float generator follows the double one on the six-joint arm to float's round-off,
/// relative to each output's range over the move.
TEST(ChainModel, FloatFollowsDoubleSixJoint) {
  const auto d = urdf::description<6>(test::load_robot("six_joint"));
  const std::array<double, 6> a{0, -1.2, 0.6, -0.9, 0.3, 0}, b{1.0, -0.4, 1.3, -1.8, 1.1, 0.7};
  chain::ChainGenerator<double, 6> gd;
  chain::ChainGenerator<float, 6> gf;
  ASSERT_TRUE(gd.plan_rest_to_rest(d, a, b, 0.0, 2.0).ok());
  std::array<float, 6> af{}, bf{};
  for (int j = 0; j < 6; ++j) {
    af[j] = float(a[j]);
    bf[j] = float(b[j]);
  }
  ASSERT_TRUE(gf.plan_rest_to_rest(chain::cast<float>(d), af, bf, 0.f, 2.f).ok());
  std::vector<std::array<double, 6 * 6>> rd, rf;
  for (int k = 0; k <= 400; ++k) {
    chain::ChainSample<double, 6> sd{};
    chain::ChainSample<float, 6> sf{};
    gd.sample(double(float(k * 0.005)), sd);
    gf.sample(float(k * 0.005), sf);
    std::array<double, 36> x{}, y{};
    for (int j = 0; j < 6; ++j) {
      const auto& u = sd.x.joints[j];
      const auto& v = sf.x.joints[j];
      x[6 * j + 0] = u.theta, y[6 * j + 0] = v.theta;
      x[6 * j + 1] = u.theta_dot, y[6 * j + 1] = v.theta_dot;
      x[6 * j + 2] = u.alpha, y[6 * j + 2] = v.alpha;
      x[6 * j + 3] = u.alpha_dot, y[6 * j + 3] = v.alpha_dot;
      x[6 * j + 4] = u.torque, y[6 * j + 4] = v.torque;
      x[6 * j + 5] = u.voltage, y[6 * j + 5] = v.voltage;
    }
    rd.push_back(x);
    rf.push_back(y);
  }
  for (int c = 0; c < 36; ++c) {
    double scale = 0;
    for (const auto& r : rd) scale = std::fmax(scale, std::fabs(r[c]));
    for (std::size_t k = 0; k < rd.size(); ++k)
      ASSERT_NEAR(rf[k][c], rd[k][c], 1e-4 * scale)
          << "joint " << c / 6 << " output " << c % 6 << " sample " << k;
  }
}

}  // namespace
}  // namespace flatarm
