// `flatarm plan`: the CSV against an independent evaluation of Eq. (17) and the corrected
// Eq. (9)/(10), and bit-exactly against the library.
#include <cmath>

#include "cli_test.hpp"
#include "flatarm/flatarm.hpp"
#include "flatarm_test.hpp"

namespace flatarm::test {
namespace {

const char* const kHeader = "t,y,y_dot,y_ddot,y_d3,y_d4,theta,theta_dot,alpha,alpha_dot,torque,voltage";

/// The paper's move evaluated from the printed formulas only (no library code): Eq. (17)
/// y = 7.56 t^5 - 25.2 t^6 + 32.4 t^7 - 18.9 t^8 + 4.2 t^9, then alpha from the link equation,
/// theta = y - alpha, tau from the motor equation and V = Rm tau/(Kg Km) + Kg Km theta'
/// (Table 1, eta = 1). Long double, so the reference's own round-off is negligible.
std::vector<long double> reference_row(long double t) {
  const long double c[10] = {0, 0, 0, 0, 0, 7.56L, -25.2L, 32.4L, -18.9L, 4.2L};
  long double y[5] = {0, 0, 0, 0, 0};
  for (int r = 0; r <= 4; ++r)
    for (int k = r; k <= 9; ++k) {
      long double f = 1;
      for (int i = 0; i < r; ++i) f *= static_cast<long double>(k - i);
      y[r] += c[k] * f * std::pow(t, static_cast<long double>(k - r));
    }
  const long double m = 0.403L, Ks = 1.61L, h = 0.06L, Km = 0.00767L, Kg = 70, Jh = 0.0021L, JL = 0.0059L,
                    Rm = 2.6L, b = 0.175L, fc = 1.734L, g = -9.81L;
  const long double mgh = m * g * h;
  const long double alpha = (mgh * std::sin(y[0]) - JL * y[2]) / Ks;
  const long double alpha_dot = (mgh * std::cos(y[0]) * y[1] - JL * y[3]) / Ks;
  const long double alpha_ddot =
      (mgh * (std::cos(y[0]) * y[2] - std::sin(y[0]) * y[1] * y[1]) - JL * y[4]) / Ks;
  const long double theta = y[0] - alpha;
  const long double theta_dot = y[1] - alpha_dot;
  const long double theta_ddot = y[2] - alpha_ddot;
  // At the ends the exact rate is 0; the reference's round-off must not pick a friction sign.
  const long double sign = std::fabs(theta_dot) < 1e-12L ? 0 : (theta_dot > 0 ? 1 : -1);
  const long double tau = Jh * theta_ddot - Ks * alpha + b * theta_dot + fc * sign;
  const long double V = Rm * tau / (Kg * Km) + Kg * Km * theta_dot;
  return {t, y[0], y[1], y[2], y[3], y[4], theta, theta_dot, alpha, alpha_dot, tau, V};
}

const std::vector<std::string> kPaperMove{"plan", "--to", "0.06", "--duration", "1", "--rate", "1000"};

TEST(CliPlan, HeaderAndRowCount) {
  const CliResult r = run_cli(kPaperMove);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), kHeader);
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 1001u);
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), 12u);
  EXPECT_EQ(csv.rows.front()[0], 0.0);
  EXPECT_EQ(csv.rows.back()[0], 1.0);
}

TEST(CliPlan, PaperMoveMatchesIndependentEvaluation) {
  const Csv<double> csv = parse_csv<double>(run_cli(kPaperMove).out);
  ASSERT_EQ(csv.rows.size(), 1001u);
  for (const int k : {0, 1, 137, 250, 499, 500, 501, 730, 999, 1000}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const std::vector<long double> ref = reference_row(static_cast<long double>(k) / 1000);
    for (std::size_t col = 0; col < ref.size(); ++col)
      EXPECT_NEAR_REL(csv.rows[k][col], static_cast<double>(ref[col]), 1e-12) << "column " << col;
  }
}

/// Every field of `csv` equals, bit for bit, what the library gives at t1 + k/rate.
template <class Scalar>
void expect_matches_library(const Csv<Scalar>& csv, const Generator<Scalar>& gen, double t1, double rate) {
  Sample<Scalar> s{};
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    gen.sample(static_cast<Scalar>(t1 + static_cast<double>(k) / rate), s);
    const Scalar want[12] = {s.t,       s.y[0],        s.y[1],    s.y[2],        s.y[3],     s.y[4],
                             s.x.theta, s.x.theta_dot, s.x.alpha, s.x.alpha_dot, s.x.torque, s.x.voltage};
    for (int col = 0; col < 12; ++col)
      ASSERT_TRUE(same_bits(csv.rows[k][col], want[col]))
          << "row " << k << " column " << col << ": " << csv.rows[k][col] << " vs " << want[col];
  }
}

TEST(CliPlan, DoubleOutputReparsesToTheLibraryBits) {
  const Csv<double> csv = parse_csv<double>(run_cli(kPaperMove).out);
  Generatord gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  expect_matches_library(csv, gen, 0.0, 1000.0);
}

TEST(CliPlan, FloatOutputIsTheFloatGenerator) {
  auto args = kPaperMove;
  args.insert(args.end(), {"--scalar", "float"});
  const CliResult r = run_cli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv<float> csv = parse_csv<float>(r.out);
  ASSERT_EQ(csv.rows.size(), 1001u);
  Generatorf gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok());
  expect_matches_library(csv, gen, 0.0, 1000.0);
  // Float agrees with the reference to float accuracy relative to each column's range.
  for (const int k : {1, 250, 500, 999}) {
    const std::vector<long double> ref = reference_row(static_cast<long double>(k) / 1000);
    for (std::size_t col = 0; col < ref.size(); ++col) {
      float range = 0;
      for (const auto& row : csv.rows) range = std::fmax(range, std::fabs(row[col]));
      EXPECT_NEAR(csv.rows[k][col], static_cast<float>(ref[col]), 2e-5f * range)
          << "row " << k << " column " << col;
    }
  }
}

TEST(CliPlan, GeneralBoundaryConditionsAndOffsetStart) {
  const CliResult r = run_cli({"plan", "--from", "0.01,0.02,-0.5", "--to", "-0.2,0.1,0,0.3,-1", "--t1", "0.5",
                               "--t2", "2", "--rate", "100"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 151u);
  const std::vector<double> first{0.5, 0.01, 0.02, -0.5, 0, 0}, last{2, -0.2, 0.1, 0, 0.3, -1};
  for (std::size_t col = 0; col < first.size(); ++col) {
    EXPECT_NEAR_REL(csv.rows.front()[col], first[col], 1e-12) << "column " << col;
    EXPECT_NEAR_REL(csv.rows.back()[col], last[col], 1e-12) << "column " << col;
  }
  Generatord gen;
  ASSERT_TRUE(
      gen.plan(Parameters<double>::table1(), {0.01, 0.02, -0.5, 0, 0}, {-0.2, 0.1, 0, 0.3, -1}, 0.5, 2.0)
          .ok());
  expect_matches_library(csv, gen, 0.5, 100.0);
}

TEST(CliPlan, HoldContinuesWithTheEndState) {
  const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--rate", "10", "--hold", "0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 16u);
  for (std::size_t k = 10; k < 16; ++k) {
    EXPECT_EQ(csv.rows[k][0], static_cast<double>(k) / 10);
    for (std::size_t col = 1; col < 12; ++col) EXPECT_TRUE(same_bits(csv.rows[k][col], csv.rows[10][col]));
  }
  EXPECT_EQ(csv.rows.back()[1], 0.06);
  EXPECT_EQ(csv.rows.back()[7], 0.0);  // at rest
}

TEST(CliPlan, GridIncludesEndsOnTheGridUpToRoundOff) {
  // 0.29 * 100 = 28.999999999999996 in double: the end must still be included.
  Csv<double> csv = parse_csv<double>(run_cli({"plan", "--to", "1", "--t2", "0.29", "--rate", "100"}).out);
  ASSERT_EQ(csv.rows.size(), 30u);
  EXPECT_EQ(csv.rows.back()[0], 0.29);
  // Off the grid: the last sample is the last grid point before t2.
  csv = parse_csv<double>(run_cli({"plan", "--to", "1", "--t2", "1.05", "--rate", "10"}).out);
  ASSERT_EQ(csv.rows.size(), 11u);
  EXPECT_EQ(csv.rows.back()[0], 1.0);
  // Times are t1 + k/rate, not accumulated.
  csv =
      parse_csv<double>(run_cli({"plan", "--to", "1", "--t1", "0.1", "--duration", "1", "--rate", "3"}).out);
  ASSERT_EQ(csv.rows.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(csv.rows[k][0], 0.1 + static_cast<double>(k) / 3);
}

TEST(CliPlan, NegativeNumbersAreValues) {
  const CliResult r =
      run_cli({"plan", "--from", "-0.06", "--to", "+0.06", "--t1", "-1", "--t2", "-0.5", "--rate", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.rows.front()[0], -1.0);
  EXPECT_EQ(csv.rows.front()[1], -0.06);
  EXPECT_EQ(csv.rows.back()[1], 0.06);
}

TEST(CliPlan, OutputFileHasTheSameBytesAndNoLeftovers) {
  const auto dir = scratch_dir();
  const auto file = dir / "move.csv";
  write_text(file, "old contents\n");
  auto args = kPaperMove;
  args.insert(args.end(), {"--output", file.string()});
  const CliResult r = run_cli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read_text(file), run_cli(kPaperMove).out);
  EXPECT_EQ(entries_in(dir), 1u);  // the temporary was renamed, not left behind
}

TEST(CliPlan, OutputToADeviceIsWrittenDirectly) {
  auto args = kPaperMove;
  args.insert(args.end(), {"--output", "/dev/null"});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(CliPlan, SetOverridesParametersAfterTheFile) {
  const auto dir = scratch_dir();
  write_text(dir / "p.toml", "Ks = 3.0\nfc = 0.5\n");
  const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--rate", "50", "--params",
                               (dir / "p.toml").string(), "--set", "Ks=2.5", "--set", "b=0"});
  ASSERT_EQ(r.status, 0) << r.err;
  Parameters<double> p = Parameters<double>::table1();
  p.Ks = 2.5;  // --set wins over the file
  p.fc = 0.5;  // from the file
  p.b = 0;
  Generatord gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(p, 0.0, 0.06, 0.0, 1.0).ok());
  const Csv<double> csv = parse_csv<double>(r.out);
  ASSERT_EQ(csv.rows.size(), 51u);
  expect_matches_library(csv, gen, 0.0, 50.0);
}

/// A stream whose every write fails, like stdout on a full disk.
struct FailingBuf : std::streambuf {
  int overflow(int) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(CliPlan, WriteFailureOnStdoutIsStatus1) {
  FailingBuf buf;
  std::ostream out(&buf);
  std::ostringstream err;
  const char* argv[] = {"flatarm", "plan", "--to", "0.06", "--duration", "1"};
  EXPECT_EQ(cli::run(6, argv, out, err), 1);  // a resource failure, not bad input
  EXPECT_NE(err.str().find("cannot write"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace flatarm::test
