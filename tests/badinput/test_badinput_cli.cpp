// The bad-input suite over the real `flatarm` executable: each case must end with exit status
// 2, nothing on stdout, a message on stderr that names the problem, and the working directory
// exactly as before (no file created, truncated or half-written). Cases for a subcommand the
// executable does not have yet (simulate) are skipped, not passed.
//
// kKnownFailures lists cases the CLI currently gets wrong: they run as DISABLED_ tests (ctest
// shows them as "Disabled") so the suite stays green while the problem is reported.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using flatarm::test::run_cli;

namespace {

enum class Needs { Plan, Params, Simulate, Compare };

struct Case {
  const char* name;
  Needs needs;
  std::vector<std::string> args;
  const char* expect;  ///< substring (case-insensitive) of stderr that names the problem
  std::vector<std::pair<std::string, std::string>> files{};  ///< written into the case's directory first
  std::vector<std::string> dirs{};                           ///< created there first
  std::vector<std::pair<std::string, std::string>> links{};  ///< symbolic links (name, target)
};

/// Cases the CLI gets wrong today, by name.
/// Empty now: params_is_directory, params_empty_path and output_empty_path were here (exit 0)
/// until the CLI refused them.
const std::vector<std::string> kKnownFailures = {};

bool known_failure(const Case& c) {
  return std::find(kKnownFailures.begin(), kKnownFailures.end(), c.name) != kKnownFailures.end();
}

const std::vector<Case>& cases();

std::vector<Case> select(bool known) {
  std::vector<Case> out;
  for (const Case& c : cases())
    if (known_failure(c) == known) out.push_back(c);
  return out;
}

const std::string kKeep = "t,y\nthis file must survive\n";

std::vector<std::string> plan(std::vector<std::string> extra) {
  std::vector<std::string> a{"plan", "--to", "0.06", "--duration", "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
const std::string kBom = "\xEF\xBB\xBF";
const std::string kHugeBinaryLine(100000, '\xFF');

std::vector<std::string> sim(std::vector<std::string> extra) {
  std::vector<std::string> a{"simulate", "--to", "0.06", "--duration", "1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      // --- plan: malformed numbers, NaN/inf, empty values ---
      {"to_not_a_number", Needs::Plan, {"plan", "--to", "abc", "--duration", "1"}, "--to"},
      {"to_trailing_garbage", Needs::Plan, {"plan", "--to", "0.06rad", "--duration", "1"}, "0.06rad"},
      {"to_two_points", Needs::Plan, {"plan", "--to", "0.06.5", "--duration", "1"}, "0.06.5"},
      {"to_empty", Needs::Plan, {"plan", "--to", "", "--duration", "1"}, "--to"},
      {"to_nan", Needs::Plan, {"plan", "--to", "nan", "--duration", "1"}, "nan"},
      {"to_inf", Needs::Plan, {"plan", "--to", "inf", "--duration", "1"}, "inf"},
      {"to_overflow", Needs::Plan, {"plan", "--to", "1e400", "--duration", "1"}, "1e400"},
      {"to_hex", Needs::Plan, {"plan", "--to", "0x1p-4", "--duration", "1"}, "0x1p-4"},
      {"to_whitespace", Needs::Plan, {"plan", "--to", " 0.06", "--duration", "1"}, "--to"},
      {"to_empty_derivative", Needs::Plan, {"plan", "--to", "0.06,,0", "--duration", "1"}, "--to"},
      {"to_too_many_derivatives",
       Needs::Plan,
       {"plan", "--to", "0.06,0,0,0,0,0", "--duration", "1"},
       "more than 5"},
      {"from_too_many_derivatives", Needs::Plan, plan({"--from", "0,1,2,3,4,5,6"}), "--from"},
      {"from_nan_derivative", Needs::Plan, plan({"--from", "0,nan"}), "--from"},
      {"t1_inf", Needs::Plan, plan({"--t1", "-inf"}), "--t1"},
      // --- durations, times, rates ---
      {"duration_zero", Needs::Plan, {"plan", "--to", "0.06", "--duration", "0"}, "--duration"},
      {"duration_negative", Needs::Plan, {"plan", "--to", "0.06", "--duration", "-1"}, "--duration"},
      {"duration_nan", Needs::Plan, {"plan", "--to", "0.06", "--duration", "NaN"}, "--duration"},
      {"duration_tiny", Needs::Plan, {"plan", "--to", "0.06", "--duration", "1e-300"}, "duration"},
      {"duration_lost_in_t1",
       Needs::Plan,
       {"plan", "--to", "0.06", "--t1", "1e20", "--duration", "1"},
       "--duration"},
      {"t2_before_t1", Needs::Plan, {"plan", "--to", "0.06", "--t1", "2", "--t2", "1"}, "--t2"},
      {"t2_equals_t1", Needs::Plan, {"plan", "--to", "0.06", "--t1", "1", "--t2", "1"}, "--t2"},
      {"t2_and_duration", Needs::Plan, plan({"--t2", "2"}), "--t2"},
      {"no_duration", Needs::Plan, {"plan", "--to", "0.06"}, "--duration"},
      {"no_to", Needs::Plan, {"plan", "--duration", "1"}, "--to"},
      {"rate_zero", Needs::Plan, plan({"--rate", "0"}), "--rate"},
      {"rate_negative", Needs::Plan, plan({"--rate", "-1000"}), "--rate"},
      {"rate_inf", Needs::Plan, plan({"--rate", "inf"}), "--rate"},
      {"rate_huge", Needs::Plan, plan({"--rate", "1e12"}), "samples"},
      {"rate_huge_long_hold", Needs::Plan, plan({"--rate", "1e6", "--hold", "1e6"}), "samples"},
      {"hold_negative", Needs::Plan, plan({"--hold", "-1"}), "--hold"},
      {"rate_missing_value", Needs::Plan, plan({"--rate"}), "--rate"},
      // --- options ---
      {"unknown_option", Needs::Plan, plan({"--bogus"}), "--bogus"},
      {"unknown_subcommand", Needs::Plan, {"bogus"}, "bogus"},
      {"no_subcommand", Needs::Plan, {}, "subcommand"},
      {"extra_positional", Needs::Plan, plan({"stray"}), "stray"},
      {"scalar_unknown", Needs::Plan, plan({"--scalar", "long"}), "--scalar"},
      // --- parameters: --set and --params ---
      {"set_unknown_key", Needs::Plan, plan({"--set", "foo=1"}), "foo"},
      {"set_no_equals", Needs::Plan, plan({"--set", "Ks"}), "KEY=VALUE"},
      {"set_empty_value", Needs::Plan, plan({"--set", "Ks="}), "Ks"},
      {"set_nan", Needs::Plan, plan({"--set", "Ks=nan"}), "Ks"},
      {"set_negative_stiffness", Needs::Plan, plan({"--set", "Ks=-1"}), "Ks"},
      {"set_zero_inertia", Needs::Plan, plan({"--set", "JL=0"}), "JL"},
      {"set_efficiency_above_one", Needs::Plan, plan({"--set", "eta_g=1.5"}), "eta_g"},
      {"set_negative_friction", Needs::Plan, plan({"--set", "fc=-0.1"}), "fc"},
      {"set_float_underflow", Needs::Plan, plan({"--scalar", "float", "--set", "Jh=1e-50"}), "Jh"},
      {"params_missing_file", Needs::Plan, plan({"--params", "missing.toml"}), "missing.toml"},
      {"params_is_directory", Needs::Plan, plan({"--params", "adir"}), "adir", {}, {"adir"}},
      {"params_empty_path", Needs::Plan, plan({"--params", ""}), "--params"},
      {"toml_unknown_key", Needs::Plan, plan({"--params", "p.toml"}), "mass", {{"p.toml", "mass = 1\n"}}},
      {"toml_string_value", Needs::Plan, plan({"--params", "p.toml"}), "Ks", {{"p.toml", "Ks = \"1.61\"\n"}}},
      {"toml_bool_value", Needs::Plan, plan({"--params", "p.toml"}), "m", {{"p.toml", "m = true\n"}}},
      {"toml_array_value", Needs::Plan, plan({"--params", "p.toml"}), "JL", {{"p.toml", "JL = [1, 2]\n"}}},
      {"toml_table", Needs::Plan, plan({"--params", "p.toml"}), "arm", {{"p.toml", "[arm]\nm = 1\n"}}},
      {"toml_duplicate_key",
       Needs::Plan,
       plan({"--params", "p.toml"}),
       "p.toml:2",
       {{"p.toml", "m = 0.4\nm = 0.5\n"}}},
      {"toml_syntax_error", Needs::Plan, plan({"--params", "p.toml"}), "p.toml", {{"p.toml", "m = = 1\n"}}},
      {"toml_nan_value", Needs::Plan, plan({"--params", "p.toml"}), "Rm", {{"p.toml", "Rm = nan\n"}}},
      {"toml_inf_value", Needs::Plan, plan({"--params", "p.toml"}), "b", {{"p.toml", "b = inf\n"}}},
      {"toml_negative_mass", Needs::Plan, plan({"--params", "p.toml"}), "m", {{"p.toml", "m = -0.4\n"}}},
      {"toml_binary_garbage",
       Needs::Plan,
       plan({"--params", "p.toml"}),
       "p.toml",
       {{"p.toml", std::string("\x00\xff\xfe m = 1", 9)}}},
      {"toml_integer_overflow",
       Needs::Plan,
       plan({"--params", "p.toml"}),
       "p.toml",
       {{"p.toml", "m = 99999999999999999999999\n"}}},
      // --- output files: never created, truncated or half-written on failure ---
      {"output_missing_dir", Needs::Plan, plan({"--output", "nodir/out.csv"}), "nodir"},
      {"output_is_directory", Needs::Plan, plan({"--output", "adir"}), "adir", {}, {"adir"}},
      {"output_under_a_file",
       Needs::Plan,
       plan({"--output", "keep.csv/out.csv"}),
       "keep.csv",
       {{"keep.csv", kKeep}}},
      {"output_kept_on_bad_rate",
       Needs::Plan,
       plan({"--output", "keep.csv", "--rate", "-5"}),
       "--rate",
       {{"keep.csv", kKeep}}},
      {"output_kept_on_bad_params",
       Needs::Plan,
       plan({"--output", "keep.csv", "--params", "p.toml"}),
       "Ks",
       {{"keep.csv", kKeep}, {"p.toml", "Ks = 0\n"}}},
      {"output_kept_on_huge_rate",
       Needs::Plan,
       plan({"-o", "keep.csv", "--rate", "1e15"}),
       "samples",
       {{"keep.csv", kKeep}}},
      {"output_empty_path", Needs::Plan, plan({"--output", ""}), "--output"},
      // --- params subcommand ---
      {"params_unknown_option", Needs::Params, {"params", "--bogus"}, "--bogus"},
      {"params_set_bad_number", Needs::Params, {"params", "--set", "Ks=abc"}, "abc"},
      {"params_set_invalid_physics", Needs::Params, {"params", "--set", "Rm=0"}, "Rm"},
      {"params_toml_wrong_type",
       Needs::Params,
       {"params", "--params", "p.toml"},
       "Kg",
       {{"p.toml", "Kg = \"seventy\"\n"}}},
      {"params_output_missing_dir", Needs::Params, {"params", "--output", "nodir/p.toml"}, "nodir"},
      {"params_output_kept",
       Needs::Params,
       {"params", "--output", "keep.csv", "--set", "m=-1"},
       "m",
       {{"keep.csv", kKeep}}},
      {"params_positional", Needs::Params, {"params", "stray"}, "stray"},
      // --- simulate (skipped until the CLI has it) ---
      {"simulate_to_nan", Needs::Simulate, {"simulate", "--to", "nan", "--duration", "1"}, "--to"},
      {"simulate_duration_zero",
       Needs::Simulate,
       {"simulate", "--to", "0.06", "--duration", "0"},
       "--duration"},
      {"simulate_rate_zero", Needs::Simulate, sim({"--rate", "0"}), "--rate"},
      {"simulate_rate_huge", Needs::Simulate, sim({"--rate", "1e13"}), "samples"},
      {"simulate_unknown_option", Needs::Simulate, sim({"--bogus"}), "--bogus"},
      {"simulate_bad_params", Needs::Simulate, sim({"--set", "Ks=-1"}), "Ks"},
      {"simulate_toml_duplicate",
       Needs::Simulate,
       sim({"--params", "p.toml"}),
       "p.toml:2",
       {{"p.toml", "Ks = 1\nKs = 2\n"}}},
      {"simulate_output_kept",
       Needs::Simulate,
       sim({"--output", "keep.csv", "--rate", "-1"}),
       "--rate",
       {{"keep.csv", kKeep}}},
      {"simulate_output_missing_dir", Needs::Simulate, sim({"--output", "nodir/s.csv"}), "nodir"},
      // --- literals out of a double's range ---
      {"to_underflow", Needs::Plan, {"plan", "--to", "1e-400", "--duration", "1"}, "underflows"},
      {"from_derivative_underflow", Needs::Plan, plan({"--from", "0,-1e-400"}), "underflows"},
      {"set_underflow", Needs::Plan, plan({"--set", "Ks=1e-400"}), "underflows"},
      {"set_overflow", Needs::Plan, plan({"--set", "Ks=1e400"}), "overflows"},
      {"simulate_rtol_underflow", Needs::Simulate, sim({"--rtol", "1e-999"}), "underflows"},
      // --- --waypoints: every read failure is an error, nothing is read without bound ---
      {"waypoints_missing", Needs::Plan, plan({"--waypoints", "missing.txt"}), "missing.txt"},
      {"waypoints_is_directory", Needs::Plan, plan({"--waypoints", "adir"}), "is a directory", {}, {"adir"}},
      {"waypoints_unreadable", Needs::Plan, plan({"--waypoints", "/proc/self/mem"}), "cannot read"},
      {"waypoints_dev_zero", Needs::Plan, plan({"--waypoints", "/dev/zero"}), "larger than 1 MiB"},
      {"waypoints_dev_urandom", Needs::Plan, plan({"--waypoints", "/dev/urandom"}), "larger than 1 MiB"},
      {"waypoints_too_large",
       Needs::Plan,
       plan({"--waypoints", "w.txt"}),
       "larger than 1 MiB",
       {{"w.txt", std::string((1 << 20) + 1, '\n')}}},
      {"waypoints_binary",
       Needs::Plan,
       plan({"--waypoints", "w.txt"}),
       "binary",
       {{"w.txt", std::string("0.03@0.5\n\0\x01\x02", 12)}}},
      {"waypoints_huge_binary_line",
       Needs::Plan,
       plan({"--waypoints", "w.txt"}),
       "\\xFF\\xFF... (100000 bytes)",
       {{"w.txt", kHugeBinaryLine}}},
      {"set_huge_value_echo_capped",
       Needs::Plan,
       plan({"--set", "Ks=" + std::string(100000, 'x')}),
       "xxx... (100003 bytes)",
       {}},
      {"waypoints_bom_then_garbage",
       Needs::Plan,
       plan({"--waypoints", "w.txt"}),
       "w.txt:1: 'abc'",
       {{"w.txt", kBom + "abc\n"}}},
      {"waypoints_underflow",
       Needs::Plan,
       plan({"--waypoints", "w.txt"}),
       "underflows",
       {{"w.txt", "1e-400\n"}}},
      {"simulate_waypoints_dev_zero", Needs::Simulate, sim({"--waypoints", "/dev/zero"}),
       "larger than 1 MiB"},
      // --- output names ---
      {"output_dangling_link",
       Needs::Plan,
       plan({"--output", "link.csv"}),
       "symbolic link",
       {},
       {},
       {{"link.csv", "nowhere/x.csv"}}},
      // --- compare: grids, outputs, parameters ---
      {"compare_dt_empty_grid", Needs::Compare, {"compare", "--quick", "--dt", "1e-9"}, "--dt"},
      {"compare_dt_over_cap", Needs::Compare, {"compare", "--quick", "--dt", "3e-6"}, "--dt"},
      {"compare_dt_zero", Needs::Compare, {"compare", "--quick", "--dt", "0"}, "--dt"},
      {"compare_same_file",
       Needs::Compare,
       {"compare", "--quick", "--csv", "a.csv", "--markdown", "a.csv"},
       "same file"},
      {"compare_same_file_spelled_twice",
       Needs::Compare,
       {"compare", "--quick", "--csv", "a.csv", "--markdown", "adir/../a.csv"},
       "same file",
       {},
       {"adir"}},
      {"compare_same_file_through_link",
       Needs::Compare,
       {"compare", "--quick", "--csv", "a.csv", "--markdown", "link.csv"},
       "same file",
       {{"a.csv", kKeep}},
       {},
       {{"link.csv", "a.csv"}}},
      {"compare_same_file_as_traces",
       Needs::Compare,
       {"compare", "--quick", "--csv", "t-exact.csv", "--traces", "t"},
       "same file"},
      {"compare_gains_from_bad_parameter", Needs::Compare, {"compare", "--quick", "--set", "Jh=1e308"}, "Jh"},
      {"compare_set_underflow", Needs::Compare, {"compare", "--quick", "--set", "Ks=1e-400"}, "underflows"},
  };
  return all;
}

std::string quoted(const std::vector<std::string>& args) {
  std::string s = "flatarm";
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

void PrintTo(const Case& c, std::ostream* os) { *os << quoted(c.args); }

/// Every file below `dir` with its contents (directories as "<dir>", links as their target).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_symlink()) {
      s[rel] = "<link to " + fs::read_symlink(e.path()).string() + ">";
    } else if (e.is_directory()) {
      s[rel] = "<dir>";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream c;
      c << in.rdbuf();
      s[rel] = c.str();
    }
  }
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// The subcommands the executable has, from its --help.
bool has_subcommand(const std::string& name) {
  static const std::string help = [] {
    const fs::path tmp = fs::temp_directory_path();
    return run_cli(FLATARM_EXE, {"--help"}, tmp.string()).out;
  }();
  return help.find("  " + name) != std::string::npos;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitTwoMessageNoOutputNoFile) {
  const Case& c = GetParam();
  if (c.needs == Needs::Simulate && !has_subcommand("simulate"))
    GTEST_SKIP() << "flatarm has no 'simulate' subcommand yet";
  if (c.needs == Needs::Compare && !has_subcommand("compare"))
    GTEST_SKIP() << "flatarm has no 'compare' subcommand";
  const fs::path dir = fs::temp_directory_path() /
                       ("flatarm-badinput-" + std::string(c.name) + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& d : c.dirs) fs::create_directories(dir / d);
  for (const auto& [name, text] : c.files) std::ofstream(dir / name, std::ios::binary) << text;
  for (const auto& [name, target] : c.links) fs::create_symlink(target, dir / name);
  const auto before = snapshot(dir);

  const auto r = run_cli(FLATARM_EXE, c.args, dir.string());
  SCOPED_TRACE(quoted(c.args));
  EXPECT_FALSE(r.timed_out) << "did not finish in time";
  EXPECT_EQ(r.status, 2) << "stderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout has " << r.out.size() << " bytes: " << r.out.substr(0, 200);
  EXPECT_NE(lower(r.err).find(lower(c.expect)), std::string::npos)
      << "stderr does not name '" << c.expect << "': " << r.err;
  // A message echoes at most a capped piece of what it quotes (a hostile argument or line).
  EXPECT_LT(r.err.size(), 2000u) << "stderr is " << r.err.size() << " bytes";
  EXPECT_EQ(snapshot(dir), before) << "the working directory changed (a file was created or modified)";
  fs::remove_all(dir);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(select(false)), case_name);
// gtest skips a suite whose name starts with DISABLED_ (ctest lists them as "Disabled").
INSTANTIATE_TEST_SUITE_P(DISABLED_KnownFailure, BadInput, ::testing::ValuesIn(select(true)), case_name);

// The harness itself: a valid command must pass every check the bad ones fail, so a broken
// harness (wrong executable, lost stdout) cannot make the suite pass.
TEST(BadInputHarness, ValidPlanWritesCsvAndExitsZero) {
  const fs::path dir = fs::temp_directory_path() / ("flatarm-badinput-ok-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = run_cli(FLATARM_EXE, plan({"--rate", "100"}), dir.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 100);
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto w = run_cli(FLATARM_EXE, plan({"--rate", "100", "--output", "ok.csv"}), dir.string());
  EXPECT_EQ(w.status, 0) << w.err;
  EXPECT_TRUE(w.out.empty());
  EXPECT_TRUE(fs::exists(dir / "ok.csv"));
  fs::remove_all(dir);
}

}  // namespace
