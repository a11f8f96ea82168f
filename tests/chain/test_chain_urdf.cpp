// flatarm_urdf: the serial chain from a URDF (fixed joints merged, unsupported joints and
// branches named), the joints TOML (missing, unknown joints and keys named) and JOINT.KEY=VALUE.

#include <cmath>
#include <string>

#include "chain_test.hpp"
#include "flatarm/chain/model.hpp"

namespace flatarm {
namespace {

std::string link(const std::string& name, double mass = 1.0) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"0 0 0.1\"/><mass value=\"" +
         std::to_string(mass) +
         "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
         "izz=\"0.01\"/></inertial></link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& axis = "0 1 0") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.3\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"" +
         axis + "\"/>" +
         (type == "revolute" || type == "prismatic"
              ? "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
              : "") +
         "</joint>";
}

std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?><robot name=\"r\">" + body + "</robot>";
}

bool read(const std::string& xml, urdf::Robot& r, std::string& error) {
  return urdf::read_urdf(xml, "test.urdf", r, error);
}

TEST(ChainUrdf, ExamplesReadInChainOrder) {
  const urdf::Robot six = test::load_robot("six_joint");
  ASSERT_EQ(six.size(), 6);
  EXPECT_EQ(six.joints[0].name, "shoulder_pan_joint");
  EXPECT_EQ(six.joints[5].name, "wrist_3_joint");
  // The payload (1 kg) is merged into the last link through two fixed joints.
  EXPECT_NEAR(six.joints[5].link.mass, 0.1879 + 1.0, 1e-12);
  EXPECT_NEAR(six.joints[0].frame.origin_p.z(), 0.089159, 1e-15);
  EXPECT_EQ(six.joints[3].drive.Ks, 3000.0);
  const urdf::Robot two = test::load_robot("two_link");
  ASSERT_EQ(two.size(), 2);
  EXPECT_NEAR(two.joints[1].link.mass, 0.8, 1e-15);
  EXPECT_EQ(two.gravity, Eigen::Vector3d(0, 0, -9.81));
}

TEST(ChainUrdf, FixedJointsBeforeTheFirstJointAndBetweenJointsCompose) {
  // root -(fixed)- a -(revolute j1)- b -(fixed)- c -(revolute j2)- d, against KDL's chain that
  // keeps the fixed joints as segments.
  const std::string xml = robot(
      link("root") + joint("f0", "fixed", "root", "a") + link("a") + joint("j1", "revolute", "a", "b") +
      link("b", 2.0) + joint("f1", "fixed", "b", "c") + link("c", 0.5) + joint("j2", "continuous", "c", "d") +
      link("d", 0.7) + joint("f2", "fixed", "d", "e") + link("e", 0.3));
  urdf::Robot r;
  std::string error;
  ASSERT_TRUE(read(xml, r, error)) << error;
  ASSERT_EQ(r.size(), 2);
  EXPECT_EQ(r.joints[0].name, "j1");
  EXPECT_EQ(r.joints[1].name, "j2");
  EXPECT_NEAR(r.joints[0].link.mass, 2.5, 1e-15);
  EXPECT_NEAR(r.joints[1].link.mass, 1.0, 1e-15);
  const std::string path = ::testing::TempDir() + "/chain_fixed.urdf";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(xml.c_str(), f);
    std::fclose(f);
  }
  const KDL::Chain kdl = test::kdl_chain_from_urdf(path);
  const auto md = chain::ChainModel<double, 2>::from(urdf::description<2>(r));
  auto g = test::rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, 2> q{}, qd{}, qdd{}, tau{};
    for (int j = 0; j < 2; ++j) {
      q[j] = test::uniform<double>(g, -3, 3);
      qd[j] = test::uniform<double>(g, -3, 3);
      qdd[j] = test::uniform<double>(g, -10, 10);
    }
    md.rigid_torque(q, qd, qdd, tau);
    const auto ref = test::kdl_torque<2>(kdl, r.gravity, q, qd, qdd);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(tau[j], ref[j], 1e-12 * (std::fabs(ref[0]) + std::fabs(ref[1])));
  }
}

TEST(ChainUrdf, UnsupportedJointsAndBranchesAreNamed) {
  struct Case {
    std::string xml;
    std::string expect;
  };
  const Case cases[] = {
      {robot(link("a") + joint("slide", "prismatic", "a", "b") + link("b")), "joint 'slide' is prismatic"},
      {robot(link("a") + joint("j1", "revolute", "a", "b") + link("b") + joint("fly", "floating", "b", "c") +
             link("c")),
       "joint 'fly' is floating"},
      {robot(link("a") + joint("flat", "planar", "a", "b") + link("b")), "joint 'flat' is planar"},
      {robot(link("a") + joint("j1", "revolute", "a", "b") + link("b") + joint("j2", "revolute", "a", "c") +
             link("c")),
       "branches into joints 'j1' and 'j2'"},
      {robot(link("a") + joint("f", "fixed", "a", "b") + link("b")), "no revolute or continuous joint"},
      {robot(link("a") + joint("j1", "revolute", "a", "b", "0 0 0") + link("b")), ""},
      {"<robot name=\"r\"><link name=\"a\"/>", "not a valid URDF"},
  };
  for (const Case& c : cases) {
    urdf::Robot r;
    std::string error;
    EXPECT_FALSE(read(c.xml, r, error)) << c.xml;
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    EXPECT_NE(error.find("test.urdf"), std::string::npos) << error;
  }
  // A fixed side branch without moving joints (a sensor) is merged, not a branch.
  urdf::Robot r;
  std::string error;
  EXPECT_TRUE(
      read(robot(link("a") + joint("j1", "revolute", "a", "b") + link("b") + joint("cam", "fixed", "b", "s") +
                 link("s", 0.25) + joint("j2", "revolute", "b", "c") + link("c")),
           r, error))
      << error;
  ASSERT_EQ(r.size(), 2);
  EXPECT_NEAR(r.joints[0].link.mass, 1.25, 1e-15);
  // Eight joints are more than the core is compiled for.
  std::string body = link("l0");
  for (int j = 0; j < 8; ++j)
    body +=
        joint("j" + std::to_string(j), "continuous", "l" + std::to_string(j), "l" + std::to_string(j + 1)) +
        link("l" + std::to_string(j + 1));
  EXPECT_FALSE(read(robot(body), r, error));
  EXPECT_NE(error.find("more than 7 joints"), std::string::npos) << error;
}

TEST(ChainUrdf, JointsTomlNamesMissingAndUnknownJointsAndKeys) {
  urdf::Robot r = test::load_robot("two_link");
  const std::string full =
      "Ks = 1\nJh = 1\nb = 0\nfc = 0\nKm = 0.1\nKg = 10\nRm = 1\neta_g = 1\neta_m = 1\nvmax = 10\nimax = 1\n";
  std::string error;
  urdf::Robot ok = r;
  EXPECT_TRUE(
      urdf::load_joints_toml("[joints.shoulder]\n" + full + "[joints.elbow]\n" + full, "j.toml", ok, error))
      << error;
  EXPECT_EQ(ok.joints[1].drive.Kg, 10.0);
  struct Case {
    std::string toml;
    std::string expect;
  };
  const Case cases[] = {
      {"[joints.shoulder]\n" + full,
       "joint 'elbow' is missing Ks, Jh, b, fc, Km, Kg, Rm, eta_g, eta_m, vmax, imax"},
      {"[joints.shoulder]\nKs = 1\n[joints.elbow]\n" + full, "joint 'shoulder' is missing Jh,"},
      {"[joints.wrist]\n" + full, "unknown joint 'wrist'"},
      {"[joints.shoulder]\nKs = 1\nJL = 2\n", "joint 'shoulder': unknown key 'JL'"},
      {"[joints.shoulder]\nKs = \"stiff\"\n", "Ks must be a number"},
      {"gravity = 1\n", "unknown key 'gravity'"},
      {"[joints.shoulder\n", "invalid TOML"},
  };
  for (const Case& c : cases) {
    urdf::Robot copy = r;
    EXPECT_FALSE(urdf::load_joints_toml(c.toml, "j.toml", copy, error)) << c.toml;
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    EXPECT_EQ(copy.joints[0].drive.Ks, r.joints[0].drive.Ks) << "unchanged on failure";
  }
}

TEST(ChainUrdf, SetAndCheck) {
  urdf::Robot r = test::load_robot("two_link");
  std::string error;
  EXPECT_TRUE(urdf::apply_joint_set("elbow.Ks=250", r, error)) << error;
  EXPECT_EQ(r.joints[1].drive.Ks, 250.0);
  EXPECT_TRUE(urdf::check_robot(r).empty());
  EXPECT_FALSE(urdf::apply_joint_set("knee.Ks=1", r, error));
  EXPECT_NE(error.find("unknown joint 'knee'"), std::string::npos) << error;
  EXPECT_FALSE(urdf::apply_joint_set("elbow.JL=1", r, error));
  EXPECT_NE(error.find("unknown key 'JL'"), std::string::npos) << error;
  EXPECT_FALSE(urdf::apply_joint_set("elbow.Ks=nan", r, error));
  EXPECT_FALSE(urdf::apply_joint_set("Ks=1", r, error));
  EXPECT_TRUE(urdf::apply_joint_set("shoulder.b=-1", r, error));
  EXPECT_EQ(urdf::check_robot(r), "joint 'shoulder': b must be >= 0 (got -1)");
  EXPECT_TRUE(urdf::apply_joint_set("shoulder.b=0", r, error));
  EXPECT_TRUE(urdf::apply_joint_set("shoulder.Ks=1e-60", r, error));
  EXPECT_TRUE(urdf::check_robot(r).empty());
  EXPECT_NE(urdf::check_robot(r, true).find("when rounded to float"), std::string::npos);
  Eigen::Vector3d gv;
  EXPECT_TRUE(urdf::parse_gravity("0,-9.81,+1", gv, error)) << error;
  EXPECT_EQ(gv, Eigen::Vector3d(0, -9.81, 1));
  EXPECT_FALSE(urdf::parse_gravity("0,0", gv, error));
  EXPECT_FALSE(urdf::parse_gravity("0,0,0,1", gv, error));
  EXPECT_FALSE(urdf::parse_gravity("0,x,1", gv, error));
  EXPECT_FALSE(urdf::parse_gravity("0,inf,1", gv, error));
}

}  // namespace
}  // namespace flatarm
