// `flatarm simulate --robot`: the CSV's columns per joint, tracking of the example robots, the
// mismatched plant, the rigid and zero inputs, N = 1 against the single-link simulate, errors.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test.hpp"

namespace flatarm {
namespace {

using test::run_cli;

const std::string kRobots = FLATARM_ROBOTS;
constexpr int kPerJoint = 8;  // theta, theta_dot, alpha, alpha_dot, y, voltage, y_ref, error
enum Col { Theta, ThetaDot, Alpha, AlphaDot, Y, Voltage, YRef, Error };

std::vector<std::string> robot(const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> a{"simulate", "--robot", kRobots + "/" + name + ".urdf", "--joints",
                             kRobots + "/" + name + ".toml"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<std::string> two_link(std::vector<std::string> extra) {
  std::vector<std::string> a{"--to", "0.8,-0.6", "--duration", "1", "--hold", "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return robot("two_link", a);
}

double col(const std::vector<double>& row, int joint, Col c) { return row[1 + kPerJoint * joint + c]; }

double max_error(const test::Csv<double>& csv, int joint) {
  double worst = 0;
  for (const auto& row : csv.rows) worst = std::fmax(worst, std::fabs(col(row, joint, Error)));
  return worst;
}

TEST(CliChainSimulate, TwoLinkTracksWithinTenNanoradians) {
  const auto r = run_cli(two_link({}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  EXPECT_EQ(
      csv.header,
      "t,shoulder.theta,shoulder.theta_dot,shoulder.alpha,shoulder.alpha_dot,shoulder.y,shoulder.voltage,"
      "shoulder.y_ref,shoulder.error,elbow.theta,elbow.theta_dot,elbow.alpha,elbow.alpha_dot,elbow.y,"
      "elbow.voltage,elbow.y_ref,elbow.error");
  ASSERT_EQ(csv.rows.size(), 2001u);
  EXPECT_EQ(csv.rows.back()[0], 2.0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(max_error(csv, j), 1e-8) << "joint " << j;
    for (const auto& row : csv.rows) {
      EXPECT_EQ(col(row, j, Y), col(row, j, Theta) + col(row, j, Alpha));
      EXPECT_EQ(col(row, j, Error), col(row, j, Y) - col(row, j, YRef));
    }
    EXPECT_EQ(col(csv.rows.back(), j, ThetaDot), 0.0);  // held at the end
  }
  EXPECT_EQ(col(csv.rows.front(), 0, YRef), 0.0);
  EXPECT_EQ(col(csv.rows.back(), 1, YRef), -0.6);
  EXPECT_NE(r.err.find("joint shoulder: max |error| = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("joint elbow: max |error| = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("motor stuck"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CVODE "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stick/slip switches "), std::string::npos) << r.err;
}

TEST(CliChainSimulate, SixJointTracksThroughAMotorReversal) {
  const auto r =
      run_cli(robot("six_joint", {"--to", "0.7,-0.5,0.6,0.3,-0.4,0.5", "--duration", "1", "--hold", "0.5"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 1501u);
  bool reversal = false;
  for (int j = 0; j < 6; ++j) {
    EXPECT_LE(max_error(csv, j), 1e-8) << "joint " << j;
    bool pos = false, neg = false;
    for (const auto& row : csv.rows) pos |= col(row, j, ThetaDot) > 0, neg |= col(row, j, ThetaDot) < 0;
    reversal |= pos && neg;
  }
  EXPECT_TRUE(reversal) << "some motor's theta' changes sign";
}

TEST(CliChainSimulate, MismatchedPlantDeviates) {
  // A stiffer shoulder spring and a heavier forearm than planned: the links miss the plan.
  const auto exact = run_cli(two_link({}));
  const auto off = run_cli(two_link({"--plant-set", "shoulder.Ks=120", "--plant-set", "elbow.mass=0.5"}));
  ASSERT_EQ(off.status, 0) << off.err;
  const auto a = test::parse_csv<double>(exact.out), b = test::parse_csv<double>(off.out);
  EXPECT_GT(max_error(b, 0), 1e-4);
  EXPECT_GT(max_error(b, 1), 1e-4);
  // The same feed-forward voltage drives both until the plant's response differs.
  EXPECT_EQ(col(a.rows[0], 0, Voltage), col(b.rows[0], 0, Voltage));
}

TEST(CliChainSimulate, PlantJointsFileReplacesTheDrives) {
  // The planner's TOML with the shoulder spring doubled, as the plant's joints.
  const auto path = std::filesystem::temp_directory_path() / "flatarm_chain_plant_joints.toml";
  {
    std::ifstream in(kRobots + "/two_link.toml");
    std::ofstream out(path);
    std::string line;
    bool shoulder = false;
    while (std::getline(in, line)) {
      if (line.rfind("[joints.", 0) == 0) shoulder = line == "[joints.shoulder]";
      if (shoulder && line.rfind("Ks = ", 0) == 0) line = "Ks = 200.0";
      out << line << "\n";
    }
  }
  const auto same = run_cli(two_link({"--plant-set", "shoulder.Ks=200"}));
  const auto file = run_cli(two_link({"--plant-joints", path.string()}));
  std::filesystem::remove(path);
  ASSERT_EQ(file.status, 0) << file.err;
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(file.out, same.out);
  EXPECT_GT(max_error(test::parse_csv<double>(file.out), 0), 1e-4);
}

TEST(CliChainSimulate, FloatFeedForwardSampledAndHeld) {
  const auto r = run_cli(two_link({"--scalar", "float"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  // The held float voltage: each row's voltage is the float generator's at that sample time.
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(max_error(csv, j), 5e-3);
    for (const auto& row : csv.rows)
      EXPECT_EQ(col(row, j, Voltage), static_cast<double>(static_cast<float>(col(row, j, Voltage))));
  }
}

TEST(CliChainSimulate, RigidFeedForwardLeavesResidualVibration) {
  const auto flat = run_cli(two_link({}));
  const auto rigid = run_cli(two_link({"--input", "rigid"}));
  ASSERT_EQ(rigid.status, 0) << rigid.err;
  const auto a = test::parse_csv<double>(flat.out), b = test::parse_csv<double>(rigid.out);
  for (int j = 0; j < 2; ++j) EXPECT_GT(max_error(b, j), 1e3 * max_error(a, j)) << "joint " << j;
}

TEST(CliChainSimulate, ZeroInputHasNoReference) {
  const auto r = run_cli(two_link({"--input", "zero", "--rate", "100"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = test::split(r.out, '\n');
  ASSERT_GT(lines.size(), 2u);
  const auto fields = test::split(lines[1], ',');
  ASSERT_EQ(fields.size(), 17u);
  EXPECT_EQ(fields[7], "");
  EXPECT_EQ(fields[8], "");
  EXPECT_EQ(fields[16], "");
  EXPECT_EQ(fields[6], "0");  // 0 V
  EXPECT_EQ(r.err.find("max |error|"), std::string::npos) << r.err;
}

TEST(CliChainSimulate, OneJointEqualsTheSingleLinkSimulate) {
  const auto chain = run_cli(robot("paper_arm", {"--to", "0.06", "--duration", "1", "--hold", "1"}));
  const auto single = run_cli({"simulate", "--to", "0.06", "--duration", "1", "--hold", "1"});
  ASSERT_EQ(chain.status, 0) << chain.err;
  ASSERT_EQ(single.status, 0) << single.err;
  const auto a = test::parse_csv<double>(chain.out), b = test::parse_csv<double>(single.out);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    EXPECT_EQ(a.rows[k][0], b.rows[k][0]);
    for (int c = 0; c < kPerJoint; ++c) {
      const double tol = c == Voltage ? 1e-9 : c == ThetaDot || c == AlphaDot ? 1e-8 : 1e-10;
      EXPECT_NEAR(a.rows[k][1 + c], b.rows[k][1 + c], tol) << "row " << k << " column " << c;
    }
  }
}

void expect_usage_error(const std::vector<std::string>& args, const std::string& message) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

TEST(CliChainSimulate, BadInputNamesWhatIsWrong) {
  expect_usage_error(robot("two_link", {"--to", "0.8", "--duration", "1"}), "--to: expected 2 values");
  expect_usage_error(robot("two_link", {"--to", "0.8,x", "--duration", "1"}), "--to: 'x'");
  expect_usage_error(robot("two_link", {"--from", "0,0,0", "--to", "0.8,0", "--duration", "1"}),
                     "--from: expected 2 values");
  expect_usage_error(two_link({"--plant-set", "wrist.Ks=1"}),
                     "--plant-set 'wrist.Ks=1': unknown joint 'wrist'");
  expect_usage_error(two_link({"--plant-set", "elbow.Ks=-1"}), "plant joint 'elbow'");
  expect_usage_error(two_link({"--plant-set", "elbow.mass=-1"}), "--plant-set 'elbow.mass=-1'");
  expect_usage_error(two_link({"--input", "ramp"}), "--input");
  expect_usage_error(two_link({"--x0", "1,2,3"}), "--x0: expected 8 numbers");
  expect_usage_error(two_link({"--plant-params", "x.toml"}), "--plant-params");
  expect_usage_error(two_link({"--min-time"}), "--min-time");
  expect_usage_error(two_link({"--plant-joints", "/nonexistent/plant.toml"}), "--plant-joints: cannot read");
  expect_usage_error({"simulate", "--joints", kRobots + "/two_link.toml", "--to", "1", "--duration", "1"},
                     "--joints needs --robot");
  expect_usage_error(
      robot("two_link", {"--to", "0.8,0", "--duration", "1", "--joints", kRobots + "/six_joint.toml"}),
      "--joints");
}

TEST(CliChainSimulate, BadInputLeavesNoOutputFile) {
  const auto path = std::filesystem::temp_directory_path() / "flatarm_chain_simulate_bad.csv";
  std::filesystem::remove(path);
  const auto r = run_cli(two_link({"--plant-set", "elbow.Ks=0", "--output", path.string()}));
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(path));
  const auto ok = run_cli(two_link({"--rate", "10", "--output", path.string()}));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.out, "");
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}

TEST(CliChainSimulate, SolverFailureExitsOne) {
  const auto r = run_cli(two_link({"--plant-set", "elbow.Jh=1e-300", "--plant-set", "elbow.Ks=1e300"}));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("flatarm simulate: "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flatarm
