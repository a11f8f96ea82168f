// `--via Y[@T]` and `--waypoints FILE`: the CSV covers the whole sequence and passes every via
// point at its time; timeless via points get minimum-time segments; errors name the input.
#include <cmath>

#include "cli_planning_test.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm_test.hpp"

namespace flatarm::test {
namespace {

const std::vector<double>* row_at(const Csv<double>& csv, double t) {
  for (const auto& row : csv.rows)
    if (std::fabs(row[kT] - t) < 1e-9) return &row;
  return nullptr;
}

TEST(CliVia, TimedViaPointsArePassedAtTheirTimes) {
  const CliResult r = run_cli({"plan", "--to", "0", "--via", "0.5@1", "--via", "-0.2@2.5", "--t2", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 4001u);
  for (const auto& [t, y] : {std::pair{1.0, 0.5}, {2.5, -0.2}, {4.0, 0.0}}) {
    const auto* row = row_at(csv, t);
    ASSERT_NE(row, nullptr) << t;
    EXPECT_NEAR((*row)[kY], y, 1e-12) << t;
    EXPECT_NEAR((*row)[kYdot], 0, 1e-12) << t;  // via points are stops
  }
  EXPECT_NE(r.err.find("sequence of 3 segments"), std::string::npos) << r.err;
}

TEST(CliVia, TimelessViaPointsAreMinimumTimeSegments) {
  const CliResult r =
      run_cli({"plan", "--to", "0", "--via", "0.5@1", "--via", "1.0", "--min-time", "--rate", "20000"});
  ASSERT_EQ(r.status, 0) << r.err;
  Limits<double> lim{};
  lim.voltage = 15;
  const double d2 = min_time_rest_to_rest(Parameters<double>::table1(), 0.5, 1.0, lim).duration;
  const double d3 = min_time_rest_to_rest(Parameters<double>::table1(), 1.0, 0.0, lim).duration;
  EXPECT_NEAR(number_after(r.err, "segment 2: minimum duration "), d2, 1e-6) << r.err;
  EXPECT_NEAR(number_after(r.err, "segment 3: minimum duration "), d3, 1e-6) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  EXPECT_NEAR(csv.rows.back()[kT], 1 + d2 + d3, 1e-5);
  EXPECT_LE(max_abs(csv, kVoltage), 15.0);  // the 1 s segment is slow; the others touch 15 V
  EXPECT_GT(max_abs(csv, kVoltage), 14.85);
}

TEST(CliVia, WaypointFileEqualsTheViaOptions) {
  const auto dir = scratch_dir();
  write_text(dir / "w.txt", "# y @ t\n0.5 @ 1\n\n-0.2@2.5  # back\n");
  const CliResult a = run_cli({"plan", "--to", "0", "--waypoints", (dir / "w.txt").string(), "--t2", "4"});
  const CliResult b = run_cli({"plan", "--to", "0", "--via", "0.5@1", "--via", "-0.2@2.5", "--t2", "4"});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  write_text(dir / "bad.txt", "0.5@1\nnope\n");
  const CliResult c = run_cli({"plan", "--to", "0", "--waypoints", (dir / "bad.txt").string(), "--t2", "4"});
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("bad.txt:2"), std::string::npos) << c.err;
}

TEST(CliVia, FloatSequenceMatchesDoubleToFloatPrecision) {
  const CliResult d = run_cli({"plan", "--to", "0", "--via", "0.5@1", "--t2", "2"});
  const CliResult f = run_cli({"plan", "--to", "0", "--via", "0.5@1", "--t2", "2", "--scalar", "float"});
  ASSERT_EQ(f.status, 0) << f.err;
  const Csv<double> cd = parse_csv<double>(d.out), cf = parse_csv<double>(f.out);
  ASSERT_EQ(cd.rows.size(), cf.rows.size());
  for (std::size_t i = 0; i < cd.rows.size(); ++i) EXPECT_NEAR(cf.rows[i][kY], cd.rows[i][kY], 1e-5) << i;
}

TEST(CliVia, ErrorsNameTheInput) {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const Case cases[] = {
      {{"plan", "--to", "0", "--via", "x@1", "--t2", "3"}, "--via: 'x@1'"},
      {{"plan", "--to", "0", "--via", "1@", "--t2", "3"}, "after '@'"},
      {{"plan", "--to", "0", "--via", "0.5@2", "--via", "0.2@1", "--t2", "3"}, "via times must increase"},
      {{"plan", "--to", "0,1", "--via", "0.5@1", "--t2", "3"}, "at rest"},
      {{"plan", "--to", "0", "--via", "0.5@1"}, "--t2 or --duration"},
      {{"plan", "--to", "0", "--waypoints", "/nonexistent/w.txt", "--t2", "3"}, "cannot read"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.message;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(CliVia, SimulatedSequenceTracks) {
  const CliResult r =
      run_cli({"simulate", "--to", "0", "--via", "0.5@1", "--via", "1.0", "--min-time", "--hold", "0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LE(number_after(r.err, "max |error| = "), 1e-9) << r.err;
}

}  // namespace
}  // namespace flatarm::test
