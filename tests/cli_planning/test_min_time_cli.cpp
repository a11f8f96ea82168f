// `flatarm plan --min-time`: the duration on stderr equals the library's, the CSV respects the
// limit and ends there; option conflicts and infeasible limits are usage errors; `simulate`
// takes the same options.
#include <cmath>

#include "cli_planning_test.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm_test.hpp"

namespace flatarm::test {
namespace {

TEST(CliMinTime, PrintsTheLibrarysDurationAndTheCsvMeetsTheLimit) {
  const CliResult r = run_cli({"plan", "--to", "0.06", "--min-time", "--vmax", "15", "--rate", "100000"});
  ASSERT_EQ(r.status, 0) << r.err;
  Limits<double> lim{};
  lim.voltage = 15;
  const MinTime<double> mt = min_time_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, lim);
  EXPECT_NEAR(number_after(r.err, "minimum duration "), mt.duration, 1e-6 * mt.duration) << r.err;
  EXPECT_NE(r.err.find("limited by voltage"), std::string::npos) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_LE(max_abs(csv, kVoltage), 15.0);
  EXPECT_GT(max_abs(csv, kVoltage), 14.85);
  EXPECT_NEAR(csv.rows.back()[kT], mt.duration, 1e-5);  // last 100 kHz sample before t2
}

TEST(CliMinTime, TorqueAndDeflectionLimitsBind) {
  CliResult r = run_cli({"plan", "--to", "1", "--min-time", "--tau-max", "2.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("limited by torque"), std::string::npos) << r.err;
  EXPECT_LE(max_abs(parse_csv<double>(r.out), kTorque), 2.5);
  r = run_cli({"plan", "--from", "0.3", "--to", "0.5", "--min-time", "--vmax", "40", "--alpha-max", "0.09"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("limited by deflection"), std::string::npos) << r.err;
}

TEST(CliMinTime, ExcludesAGivenDuration) {
  for (const char* opt : {"--duration", "--t2"}) {
    const CliResult r = run_cli({"plan", "--to", "1", "--min-time", opt, "1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("--min-time"), std::string::npos) << r.err;
  }
}

TEST(CliMinTime, InfeasibleLimitsAreUsageErrorsThatSayWhy) {
  CliResult r = run_cli({"plan", "--to", "1", "--min-time", "--vmax", "8"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("voltage needs about 9.36"), std::string::npos) << r.err;
  r = run_cli({"plan", "--to", "1", "--min-time", "--alpha-max", "0.1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("deflection"), std::string::npos) << r.err;
  r = run_cli({"plan", "--to", "1", "--min-time", "--imax", "3"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("current"), std::string::npos) << r.err;
  r = run_cli({"plan", "--to", "1", "--min-time", "--vmax", "-1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vmax"), std::string::npos) << r.err;
}

TEST(CliMinTime, LimitsWithoutMinTimeAreRefusedRatherThanIgnored) {
  const CliResult r = run_cli({"plan", "--to", "1", "--duration", "0.1", "--vmax", "15"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vmax needs --min-time"), std::string::npos) << r.err;
}

TEST(CliMinTime, VmaxDefaultsToTheParameter) {
  const CliResult a = run_cli({"plan", "--to", "1", "--min-time", "--set", "vmax=24"});
  const CliResult b = run_cli({"plan", "--to", "1", "--min-time", "--vmax", "24"});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.err, b.err);
  EXPECT_EQ(a.out, b.out);
}

TEST(CliMinTime, SimulateTakesTheSameOptions) {
  const CliResult r = run_cli({"simulate", "--to", "0.06", "--min-time", "--vmax", "15", "--hold", "0.2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("minimum duration 0.1453"), std::string::npos) << r.err;
  EXPECT_LE(number_after(r.err, "max |error| = "), 1e-9) << r.err;
}

}  // namespace
}  // namespace flatarm::test
