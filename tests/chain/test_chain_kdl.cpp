// tau_L of the chain (flatarm_urdf's merged description, Newton-Euler in Taylor arithmetic)
// against KDL's ChainIdSolver_RNE on KDL's own chain from the same URDF, on random states of
// the example robots, 1e-12 relative.

#include <cmath>

#include "chain_test.hpp"
#include "flatarm/chain/model.hpp"

namespace flatarm {
namespace {

template <int N>
void compare_with_kdl(const std::string& stem, const Eigen::Vector3d& gravity, std::uint64_t salt) {
  urdf::Robot robot = test::load_robot(stem);
  ASSERT_EQ(robot.size(), N);
  robot.gravity = gravity;
  const auto md = chain::ChainModel<double, N>::from(urdf::description<N>(robot));
  const KDL::Chain kdl = test::kdl_chain_from_urdf(test::robot_path(stem + ".urdf"));
  ASSERT_EQ(static_cast<int>(kdl.getNrOfJoints()), N);
  auto g = test::rng(salt);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<double, N> q{}, qd{}, qdd{};
    JointJets<double, N> y{};
    for (int j = 0; j < N; ++j) {
      q[j] = test::uniform<double>(g, -3.2, 3.2);
      qd[j] = test::uniform<double>(g, -4, 4);
      qdd[j] = test::uniform<double>(g, -20, 20);
      y[j] = {q[j], qd[j], qdd[j], test::uniform<double>(g, -50, 50), test::uniform<double>(g, -200, 200)};
    }
    const std::array<double, N> ref = test::kdl_torque<N>(kdl, gravity, q, qd, qdd);
    std::array<double, N> rigid{};
    md.rigid_torque(q, qd, qdd, rigid);
    std::array<std::array<double, 3>, N> series{};
    md.load_torque(y, series);
    double scale = 0;
    for (int j = 0; j < N; ++j) scale = std::fmax(scale, std::fabs(ref[j]));
    for (int j = 0; j < N; ++j) {
      EXPECT_NEAR(rigid[j], ref[j], 1e-12 * scale) << stem << " joint " << j << " trial " << trial;
      EXPECT_NEAR(series[j][0], ref[j], 1e-12 * scale) << stem << " joint " << j << " trial " << trial;
    }
  }
}

TEST(ChainKdl, PaperArm) { compare_with_kdl<1>("paper_arm", {0, 0, -9.81}, 1); }
TEST(ChainKdl, TwoLink) { compare_with_kdl<2>("two_link", {0, 0, -9.81}, 2); }
TEST(ChainKdl, SixJoint) { compare_with_kdl<6>("six_joint", {0, 0, -9.81}, 3); }
TEST(ChainKdl, SixJointTiltedGravity) { compare_with_kdl<6>("six_joint", {1.2, -3.4, -8.9}, 4); }

}  // namespace
}  // namespace flatarm
