// `flatarm params` and the TOML parameter files: round trip, Table 1, type and key errors.
#include "cli_test.hpp"
#include "flatarm/parameters.hpp"
#include "params_io.hpp"

namespace flatarm::test {
namespace {

void expect_same(const ParameterSet<double>& a, const ParameterSet<double>& b) {
  for (const auto& info : kFields)
    EXPECT_TRUE(same_bits(field_value(a, info.field), field_value(b, info.field))) << info.name;
}

TEST(CliParams, PrintsTable1AsTomlThatLoadsBack) {
  const CliResult r = run_cli({"params"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  ParameterSet<double> p{};
  for (const auto& info : kFields) field_ref(p, info.field) = -123.0;  // every field must be set
  std::string error;
  ASSERT_TRUE(cli::load_toml(r.out, "params", p, error)) << error;
  expect_same(p, ParameterSet<double>{});
  // Table 1 as printed in the paper, and the UPM-1503 amplifier.
  EXPECT_EQ(p.arm.m, 0.403);
  EXPECT_EQ(p.arm.Ks, 1.61);
  EXPECT_EQ(p.arm.Km, 0.00767);
  EXPECT_EQ(p.arm.Kg, 70.0);
  EXPECT_EQ(p.arm.g, -9.81);
  EXPECT_EQ(p.amplifier.vmax, 15.0);
  EXPECT_EQ(p.amplifier.imax, 3.0);
  // Units and descriptions as comments.
  EXPECT_NE(r.out.find("# joint stiffness [N m/rad]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nKs = 1.61\n"), std::string::npos);
  EXPECT_NE(r.out.find("\nKg = 70.0\n"), std::string::npos);  // a TOML float, not an integer
}

TEST(CliParams, OutputIsAcceptedByPlan) {
  const auto dir = scratch_dir();
  const auto file = dir / "params.toml";
  ASSERT_EQ(run_cli({"params", "--output", file.string()}).status, 0);
  const std::vector<std::string> move{"plan", "--to", "0.06", "--duration", "1", "--rate", "100"};
  auto with_file = move;
  with_file.insert(with_file.end(), {"--params", file.string()});
  const CliResult r = run_cli(with_file);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, run_cli(move).out);
}

TEST(CliParams, SetAndFileAreApplied) {
  const auto dir = scratch_dir();
  write_text(dir / "p.toml", "# comment\nKg = 50      # integers are numbers too\nJh = 2.5e-3\n");
  const CliResult r =
      run_cli({"params", "--params", (dir / "p.toml").string(), "--set", "Jh=0.003", "--set", "eta_g=0.9"});
  ASSERT_EQ(r.status, 0) << r.err;
  ParameterSet<double> p{};
  std::string error;
  ASSERT_TRUE(cli::load_toml(r.out, "params", p, error)) << error;
  ParameterSet<double> want{};
  want.arm.Kg = 50;
  want.arm.Jh = 0.003;
  want.arm.eta_g = 0.9;
  expect_same(p, want);
}

TEST(CliParams, ShortestRoundTripValuesLoadBackExactly) {
  ParameterSet<double> p{};
  p.arm.m = 0.1 + 0.2;  // 0.30000000000000004
  p.arm.h = -1e-300;
  p.arm.Kg = 1e22;
  p.amplifier.vmax = 24;
  ParameterSet<double> back{};
  std::string error;
  ASSERT_TRUE(cli::load_toml(cli::dump_toml(p), "dump", back, error)) << error;
  expect_same(back, p);
}

struct TomlCase {
  const char* text;
  const char* message;  ///< expected in the error, with the line
};

TEST(CliParams, TomlErrorsNameTheLine) {
  const TomlCase cases[] = {
      {"m = 0.4\nKs = = 1\n", "p.toml:2: invalid TOML"},
      {"m = 0.4\n\nmass = 1\n", "p.toml:3: unknown parameter 'mass'"},
      {"m = 0.4\nm = 0.5\n", "p.toml:2: invalid TOML"},  // duplicate key
      {"Ks = \"1.61\"\n", "p.toml:1: parameter Ks must be a number"},
      {"\nKs = true\n", "p.toml:2: parameter Ks must be a number"},
      {"Ks = [1.0]\n", "p.toml:1: parameter Ks must be a number"},
      {"[arm]\nKs = 1.0\n", "p.toml:1: unknown parameter 'arm'"},
      {"Ks = 1.0\nKs.x = 2\n", "p.toml:2: invalid TOML"},
  };
  const auto dir = scratch_dir();
  const auto file = (dir / "p.toml").string();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    write_text(file, c.text);
    const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--params", file});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    const CliResult q = run_cli({"params", "--params", file});
    EXPECT_EQ(q.status, 2);
    EXPECT_EQ(q.out, "");
  }
}

TEST(CliParams, TomlValuesFailValidationByName) {
  const auto dir = scratch_dir();
  const auto file = (dir / "p.toml").string();
  write_text(file, "Ks = nan\n");
  CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--params", file});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("parameter Ks must be finite"), std::string::npos) << r.err;
  write_text(file, "eta_m = 1.5\n");
  r = run_cli({"params", "--params", file});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("parameter eta_m must be in (0, 1]"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flatarm::test
