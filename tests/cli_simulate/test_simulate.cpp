// `flatarm simulate`: the CSV's shape and numbers, the defaults, plant mismatch, and errors.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test.hpp"
#include "flatarm/generator.hpp"

namespace flatarm {
namespace {

using test::run_cli;

constexpr const char* kHeader = "t,theta,theta_dot,alpha,alpha_dot,y,voltage,y_ref,error";
enum Col { T, Theta, ThetaDot, Alpha, AlphaDot, Y, Voltage, YRef, Error };

std::vector<std::string> with_move(std::vector<std::string> extra) {
  std::vector<std::string> args{"simulate", "--to", "0.06", "--duration", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

double max_abs_error(const test::Csv<double>& csv) {
  double worst = 0;
  for (const auto& row : csv.rows) worst = std::fmax(worst, std::fabs(row[Error]));
  return worst;
}

TEST(CliSimulate, PaperMoveTracksToANanoradian) {
  const auto r = run_cli(with_move({"--hold", "1"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  EXPECT_EQ(csv.header, kHeader);
  ASSERT_EQ(csv.rows.size(), 2001u);  // t1 + k/rate up to t2 + hold
  EXPECT_EQ(csv.rows[1000][T], 1.0);
  EXPECT_EQ(csv.rows.back()[T], 2.0);
  EXPECT_LE(max_abs_error(csv), 1e-9);
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row[Y], row[Theta] + row[Alpha]);
    EXPECT_EQ(row[Error], row[Y] - row[YRef]);
  }
  EXPECT_EQ(csv.rows.back()[ThetaDot], 0.0);  // at rest, stuck
  EXPECT_NE(r.err.find("max |error| = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("motor stuck"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stick/slip switches 1 (1 stick, 1 slip)"), std::string::npos) << r.err;
}

TEST(CliSimulate, DefaultsStartAtThePlansStateAndDriveItsVoltage) {
  const auto r = run_cli(
      {"simulate", "--from", "0.1", "--to", "0.2", "--t1", "0.5", "--duration", "0.5", "--rate", "200"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 101u);
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.1, 0.2, 0.5, 1.0).ok());
  for (std::size_t k : {std::size_t(0), std::size_t(37)}) {
    Sample<double> s;
    g.sample(csv.rows[k][T], s);
    EXPECT_EQ(csv.rows[k][T], 0.5 + static_cast<double>(k) / 200);
    EXPECT_EQ(csv.rows[k][Voltage], s.x.voltage);
    EXPECT_EQ(csv.rows[k][YRef], s.y[0]);
  }
  Sample<double> s0;
  g.sample(0.5, s0);
  EXPECT_EQ(csv.rows[0][Theta], s0.x.theta);
  EXPECT_EQ(csv.rows[0][Alpha], s0.x.alpha);
  EXPECT_LE(max_abs_error(csv), 1e-9);
}

TEST(CliSimulate, ZeroInputLeavesReferenceEmptyAndFallsLikeFig5) {
  const auto r = run_cli(with_move(
      {"--input", "zero", "--x0", "1,0,0,0", "--t-end", "3", "--plant-set", "fc=0", "--plant-set", "b=0"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = test::split(r.out, '\n');
  ASSERT_EQ(lines.size(), 3003u);  // header, 3001 rows, final newline
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_EQ(lines[1], "0,1,0,0,0,1,0,,");
  const auto row2000 = test::split(lines[2001], ',');
  ASSERT_EQ(row2000.size(), 9u);
  EXPECT_EQ(row2000[T], "2");
  EXPECT_NEAR(std::stod(row2000[Y]), 0.0152, 0.0005);  // see tests/sim/test_open_loop.cpp
  EXPECT_EQ(row2000[YRef], "");
  EXPECT_EQ(row2000[Error], "");
  EXPECT_EQ(r.err.find("max |error|"), std::string::npos) << r.err;
}

TEST(CliSimulate, PlantParametersDifferFromThePlanners) {
  const auto matched = run_cli(with_move({}));
  ASSERT_EQ(matched.status, 0) << matched.err;
  const auto set = run_cli(with_move({"--plant-set", "JL=0.0065"}));
  ASSERT_EQ(set.status, 0) << set.err;
  const auto path = std::filesystem::temp_directory_path() / "flatarm_cli_simulate_plant.toml";
  std::ofstream(path) << "JL = 0.0065\n";
  const auto file = run_cli(with_move({"--plant-params", path.string()}));
  std::filesystem::remove(path);
  ASSERT_EQ(file.status, 0) << file.err;
  EXPECT_LE(max_abs_error(test::parse_csv<double>(matched.out)), 1e-9);
  const double mismatch = max_abs_error(test::parse_csv<double>(set.out));
  EXPECT_GT(mismatch, 1e-5);
  EXPECT_EQ(file.out, set.out);
  // The planner's own --set changes both plan and plant: tracking stays exact.
  const auto both = run_cli(with_move({"--set", "JL=0.0065"}));
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_LE(max_abs_error(test::parse_csv<double>(both.out)), 1e-9);
}

TEST(CliSimulate, FastMoveWithReversalAndFloatGenerator) {
  const auto r = run_cli({"simulate", "--to", "0.06", "--duration", "0.3", "--hold", "0.2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  EXPECT_LE(max_abs_error(csv), 1e-9);
  bool backwards = false;
  for (const auto& row : csv.rows) backwards = backwards || row[ThetaDot] < 0;
  EXPECT_TRUE(backwards);
}

TEST(CliSimulate, FloatGeneratorIsSampledAndHeldLikeFirmware) {
  // --scalar float implies --zoh: the 1 kHz hold lags by half a sample, y' T/2 = 7.4e-5 rad;
  // float arithmetic adds little on top (tests/sim: ZeroOrderHold).
  const auto zoh = run_cli(with_move({"--zoh"}));
  const auto f = run_cli(with_move({"--scalar", "float"}));
  ASSERT_EQ(zoh.status, 0) << zoh.err;
  ASSERT_EQ(f.status, 0) << f.err;
  const double zoh_error = max_abs_error(test::parse_csv<double>(zoh.out));
  const double float_error = max_abs_error(test::parse_csv<double>(f.out));
  EXPECT_NEAR(zoh_error, 7.4e-5, 0.3e-5);
  EXPECT_NEAR(float_error, zoh_error, 0.1 * zoh_error);
}

TEST(CliSimulate, BadInputExitsTwoWithNothingOnStdout) {
  const std::vector<std::vector<std::string>> cases{
      {"--input", "ramp"},       {"--x0", "1,2,3"},
      {"--x0", "1,2,3,nan"},     {"--t-end", "0"},
      {"--t-end", "x"},          {"--rtol", "-1"},
      {"--atol", "0"},           {"--plant-set", "Ks=0"},
      {"--plant-set", "nope=1"}, {"--plant-params", "/nonexistent/plant.toml"},
      {"--method", "rk4"},       {"--tanh-friction", "0"},
      {"--rate", "0"},           {"--output", "/nonexistent/dir/x.csv"}};
  for (const auto& extra : cases) {
    const auto r = run_cli(with_move(extra));
    EXPECT_EQ(r.status, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    EXPECT_EQ(r.out, "") << extra[0];
    EXPECT_NE(r.err.find("flatarm simulate: "), std::string::npos) << r.err;
  }
  const auto missing = run_cli({"simulate", "--duration", "1"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.out, "");
}

TEST(CliSimulate, SolverFailureExitsOneWithCvodesMessage) {
  const auto r = run_cli(with_move({"--plant-set", "JL=1e300", "--plant-set", "Jh=1e-300"}));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("CV_CONV_FAILURE"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flatarm
