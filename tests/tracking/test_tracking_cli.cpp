// `flatarm simulate --control tracking`: the open loop unchanged, the CSV's meaning, the
// targets through the command line, the summary, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_test.hpp"

namespace flatarm {
namespace {

using test::run_cli;

constexpr const char* kHeader = "t,theta,theta_dot,alpha,alpha_dot,y,voltage,y_ref,error";
enum Col { T, Theta, ThetaDot, Alpha, AlphaDot, Y, Voltage, YRef, Error };

std::vector<std::string> paper(std::vector<std::string> extra) {
  std::vector<std::string> args{"simulate", "--to", "0.06", "--duration", "1", "--hold", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CliTracking, FeedforwardIsTheDefaultAndUnchanged) {
  const auto a = run_cli(paper({}));
  const auto b = run_cli(paper({"--control", "feedforward"}));
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.err.find("final offset"), std::string::npos) << a.err;
}

TEST(CliTracking, ExactAnglesTrackToATenthOfAMicroradian) {
  const auto r = run_cli(paper({"--control", "tracking", "--encoder-counts", "0"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = test::parse_csv<double>(r.out);
  EXPECT_EQ(csv.header, kHeader);
  ASSERT_EQ(csv.rows.size(), 3001u);
  double worst = 0;
  for (const auto& row : csv.rows) {
    EXPECT_NEAR(row[Y], row[Theta] + row[Alpha], 1e-15);
    EXPECT_NEAR(row[Error], row[Y] - row[YRef], 1e-15);
    worst = std::fmax(worst, std::fabs(row[Error]));
  }
  EXPECT_LE(worst, 1e-7);
  EXPECT_NE(r.err.find("final offset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual"), std::string::npos) << r.err;
}

TEST(CliTracking, CoulombTenPercentLowWithEncoders) {
  for (const char* scalar : {"double", "float"}) {
    const auto r = run_cli(paper({"--control", "tracking", "--encoder-counts", "4096", "--control-rate",
                                  "1000", "--plant-set", "fc=1.5606", "--scalar", scalar}));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto csv = test::parse_csv<double>(r.out);
    double worst = 0, peak = 0, sum = 0;
    int n = 0;
    for (const auto& row : csv.rows) {
      if (row[T] <= 1.0) worst = std::fmax(worst, std::fabs(row[Error]));
      peak = std::fmax(peak, std::fabs(row[Voltage]));
      if (row[T] >= 2.5 - 1e-9) sum += row[Y], ++n;
    }
    EXPECT_LE(worst, 5e-3) << scalar;  // flat+fb: 0.085 rad; open loop: 0.38 rad
    EXPECT_LE(peak, 15.0) << scalar;
    EXPECT_LE(std::fabs(sum / n - 0.06), 2e-3) << scalar;
  }
}

TEST(CliTracking, GainOverridesChangeTheLoop) {
  const std::vector<std::string> base{"--control", "tracking",    "--encoder-counts",
                                      "4096",      "--plant-set", "fc=1.5606"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = base;
    a.insert(a.end(), more.begin(), more.end());
    return run_cli(paper(a));
  };
  const auto d = with({}), p = with({"--poles", "15"}), five = with({"--poles", "25,25,25,25,25"});
  ASSERT_EQ(d.status, 0) << d.err;
  ASSERT_EQ(p.status, 0) << p.err;
  ASSERT_EQ(five.status, 0) << five.err;
  EXPECT_NE(d.out, p.out);
  EXPECT_EQ(d.out, five.out);  // the default is 25 rad/s
  const auto lim = with({"--voltage-limit", "9"});
  ASSERT_EQ(lim.status, 0) << lim.err;
  for (const auto& row : test::parse_csv<double>(lim.out).rows) ASSERT_LE(std::fabs(row[Voltage]), 9.0);
}

TEST(CliTracking, BadInputIsRejected) {
  const std::vector<std::vector<std::string>> bad{
      {"--control", "pid"},
      {"--encoder-counts", "4096"},  // without --control tracking
      {"--noise", "1e-4"},
      {"--control", "tracking", "--encoder-counts", "1.5"},
      {"--control", "tracking", "--encoder-counts", "-1"},
      {"--control", "tracking", "--control-rate", "0"},
      {"--control", "tracking", "--noise", "-1"},
      {"--control", "tracking", "--seed", "x"},
      {"--control", "tracking", "--poles", "1,2"},
      {"--control", "tracking", "--poles", "-3"},
      {"--control", "tracking", "--voltage-limit", "0"},
      {"--control", "tracking", "--disturbance-noise", "nan"},
      {"--control", "tracking", "--input", "zero"},
      {"--control", "tracking", "--zoh"},
  };
  const auto dir = test::scratch_dir();
  const auto file = dir / "tracking-bad.csv";
  for (auto extra : bad) {
    extra.push_back("--output");
    extra.push_back(file.string());
    const auto r = run_cli(paper(extra));
    EXPECT_EQ(r.status, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("flatarm simulate: "), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(file)) << extra[0];
  }
}

}  // namespace
}  // namespace flatarm
