// `flatarm plan --robot FILE.urdf --joints FILE.toml`: header and rows against the library,
// the paper's arm (examples/robots/paper_arm.*) against `flatarm plan --to 0.06 --duration 1`
// column for column, --set and --gravity, and bad input.

#include <cmath>
#include <filesystem>

#include "cli_test.hpp"
#include "flatarm/chain/generator.hpp"
#include "urdf_robot.hpp"

namespace flatarm {
namespace {

std::string robot(const std::string& file) { return std::string(FLATARM_ROBOTS_DIR) + "/" + file; }

std::vector<std::string> chain_args(const std::string& stem, std::vector<std::string> rest) {
  std::vector<std::string> a{"plan", "--robot", robot(stem + ".urdf"), "--joints", robot(stem + ".toml")};
  a.insert(a.end(), rest.begin(), rest.end());
  return a;
}

template <class S>
void paper_arm_equals_single_link(const char* scalar, double tol) {
  const test::CliResult c =
      test::run_cli(chain_args("paper_arm", {"--to", "0.06", "--duration", "1", "--scalar", scalar}));
  const test::CliResult s = test::run_cli({"plan", "--to", "0.06", "--duration", "1", "--scalar", scalar});
  ASSERT_EQ(c.status, 0) << c.err;
  ASSERT_EQ(s.status, 0) << s.err;
  const test::Csv<S> a = test::parse_csv<S>(c.out), b = test::parse_csv<S>(s.out);
  // The same columns, named hub.X instead of X.
  const std::vector<std::string> ha = test::split(a.header, ','), hb = test::split(b.header, ',');
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t i = 1; i < ha.size(); ++i) EXPECT_EQ(ha[i], "hub." + hb[i]);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_EQ(a.rows.size(), 1001u);
  for (std::size_t col = 0; col < hb.size(); ++col) {
    double scale = 0;
    for (const auto& row : b.rows) scale = std::fmax(scale, std::fabs(double(row[col])));
    for (std::size_t k = 0; k < a.rows.size(); ++k)
      ASSERT_NEAR(double(a.rows[k][col]), double(b.rows[k][col]), tol * scale) << hb[col] << " row " << k;
  }
}

TEST(CliChain, PaperArmUrdfEqualsTheSingleLinkPlan) { paper_arm_equals_single_link<double>("double", 1e-12); }
TEST(CliChain, PaperArmUrdfEqualsTheSingleLinkPlanInFloat) {
  paper_arm_equals_single_link<float>("float", 1e-5);
}

TEST(CliChain, SixJointRowsAreTheLibrarySamples) {
  const test::CliResult r = test::run_cli(chain_args(
      "six_joint", {"--from", "0,-1.2,0.6,-0.9,0.3,0", "--to", "1,-0.4,1.3,-1.8,1.1,0.7", "--t1", "0.5",
                    "--t2", "2.5", "--rate", "50", "--hold", "0.2", "--set", "elbow_joint.Ks=5000"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const test::Csv<double> csv = test::parse_csv<double>(r.out);
  urdf::Robot rb;
  std::string error;
  ASSERT_TRUE(urdf::read_urdf_file(robot("six_joint.urdf"), rb, error)) << error;
  ASSERT_TRUE(urdf::load_joints_file(robot("six_joint.toml"), rb, error)) << error;
  std::string expect = "t";
  for (const auto& j : rb.joints)
    for (const char* c : {"y", "y_dot", "y_ddot", "y_d3", "y_d4", "theta", "theta_dot", "alpha", "alpha_dot",
                          "torque", "voltage"})
      expect += "," + j.name + "." + c;
  EXPECT_EQ(csv.header, expect);
  ASSERT_EQ(csv.rows.size(), 111u);  // (2.5 + 0.2 - 0.5) * 50 + 1
  rb.joints[2].drive.Ks = 5000;
  chain::ChainGenerator<double, 6> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(urdf::description<6>(rb), {0, -1.2, 0.6, -0.9, 0.3, 0},
                                    {1, -0.4, 1.3, -1.8, 1.1, 0.7}, 0.5, 2.5)
                  .ok());
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const auto& row = csv.rows[k];
    ASSERT_EQ(row.size(), 67u);
    chain::ChainSample<double, 6> s{};
    gen.sample(0.5 + double(k) / 50.0, s);
    EXPECT_TRUE(test::same_bits(row[0], s.t));
    for (int j = 0; j < 6; ++j) {
      const auto& x = s.x.joints[j];
      const double want[11] = {s.y[j][0],   s.y[j][1], s.y[j][2],   s.y[j][3], s.y[j][4], x.theta,
                               x.theta_dot, x.alpha,   x.alpha_dot, x.torque,  x.voltage};
      for (int c = 0; c < 11; ++c)
        EXPECT_TRUE(test::same_bits(row[1 + 11 * j + c], want[c]))
            << "row " << k << " joint " << j << " col " << c;
    }
  }
}

TEST(CliChain, GravityOptionIsUsed) {
  const auto up = test::parse_csv<double>(
      test::run_cli(chain_args("two_link", {"--to", "0.5,0.5", "--duration", "1"})).out);
  const auto side = test::parse_csv<double>(
      test::run_cli(chain_args("two_link", {"--to", "0.5,0.5", "--duration", "1", "--gravity", "9.81,0,0"}))
          .out);
  ASSERT_EQ(up.rows.size(), side.rows.size());
  // At rest at q = 0 the links point up: no gravity torque with -z gravity, some with +x.
  EXPECT_EQ(up.rows[0][10], 0.0);
  EXPECT_GT(std::fabs(side.rows[0][10]), 0.1);
}

TEST(CliChain, BadInputExitsTwoAndWritesNothing) {
  const auto dir = test::scratch_dir();
  const std::string outfile = (dir / "out.csv").string();
  test::write_text(
      dir / "prismatic.urdf",
      "<robot name=\"p\"><link name=\"a\"/><joint name=\"slider\" type=\"prismatic\"><parent link=\"a\"/>"
      "<child link=\"b\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/></joint><link name=\"b\"/></robot>");
  test::write_text(dir / "missing.toml", "[joints.shoulder]\nKs = 1\n");
  const std::string two = robot("two_link.urdf"), two_j = robot("two_link.toml");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"plan", "--robot", (dir / "prismatic.urdf").string(), "--joints", two_j, "--to", "1", "--duration",
        "1"},
       "joint 'slider' is prismatic"},
      {{"plan", "--robot", two, "--joints", (dir / "missing.toml").string(), "--to", "1,1", "--duration",
        "1"},
       "joint 'shoulder' is missing Jh"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1,1", "--duration", "1"},
       "--to: '1,1,1' has 3 values"},
      {{"plan", "--robot", two, "--joints", two_j, "--from", "0", "--to", "1,1", "--duration", "1"},
       "--from"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,x", "--duration", "1"}, "'x' in '1,x'"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1"}, "give --t2 or --duration"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1", "--duration", "1", "--rate", "0"},
       "--rate"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1", "--duration", "1", "--set", "knee.Ks=1"},
       "unknown joint 'knee'"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1", "--duration", "1", "--set", "elbow.Rm=0"},
       "joint 'elbow': Rm must be > 0"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1", "--duration", "1", "--gravity", "0,0,nan"},
       "--gravity"},
      {{"plan", "--robot", two, "--joints", two_j, "--to", "1,1", "--duration", "1", "--min-time"},
       "--min-time does not apply to a chain"},
      {{"plan", "--robot", two, "--to", "1,1", "--duration", "1"}, "--robot needs --joints"},
      {{"plan", "--robot", robot("six_joint.urdf"), "--joints", robot("six_joint.toml"), "--to",
        "1,1,1,1,1,1", "--duration", "1", "--rate", "2e7"},
       "more than the limit of 1.2e9 fields"},
      {{"plan", "--robot", (dir / "none.urdf").string(), "--joints", two_j, "--to", "1,1", "--duration", "1"},
       "cannot read"},
  };
  for (Case c : cases) {
    c.args.push_back("--output");
    c.args.push_back(outfile);
    const test::CliResult r = test::run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.expect << ": " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(outfile)) << c.expect;
  }
  EXPECT_EQ(test::entries_in(dir), 2u);  // the two inputs: no temporary left behind
}

}  // namespace
}  // namespace flatarm
