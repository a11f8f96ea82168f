// Bad input: status 2, a message naming the problem, nothing on stdout, and an output file
// neither created nor truncated.
#include <sys/resource.h>

#include <algorithm>
#include <csignal>

#include "cli_test.hpp"

namespace flatarm::test {
namespace {

struct BadCase {
  std::vector<std::string> args;
  const char* message;  ///< must appear in stderr
};

const std::vector<BadCase>& bad_cases() {
  static const std::vector<BadCase> cases{
      {{"plan", "--to", "0.06", "--duration", "1", "--bogus"}, "--bogus"},
      {{"plan", "--to", "0.06", "--duration", "1", "extra"}, "extra"},
      {{"frobnicate"}, "unknown subcommand 'frobnicate' (known: plan params"},
      {{}, "subcommand"},
      {{"plan", "--duration", "1"}, "--to is required"},
      {{"plan", "--to", "0.06x", "--duration", "1"}, "--to: '0.06x' is not a finite number"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", "1k"}, "--rate: '1k'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", ""}, "--rate: ''"},
      {{"plan", "--to", "0.06", "--duration", " 1"}, "--duration: ' 1'"},
      {{"plan", "--to", "0x10", "--duration", "1"}, "--to: '0x10'"},
      {{"plan", "--to", "0.06,,1", "--duration", "1"}, "--to: '' in '0.06,,1'"},
      {{"plan", "--to", "nan", "--duration", "1"}, "--to: 'nan'"},
      {{"plan", "--from", "0,inf", "--to", "1", "--duration", "1"}, "--from: 'inf' in '0,inf'"},
      {{"plan", "--to", "0.06", "--duration", "-inf"}, "--duration: '-inf'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--t1", "NaN"}, "--t1: 'NaN'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--hold", "1e999"}, "--hold: '1e999'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", "0"}, "--rate (0) must be > 0"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", "-1000"}, "--rate (-1000) must be > 0"},
      {{"plan", "--to", "0.06", "--duration", "0"}, "--duration (0) must be > 0"},
      {{"plan", "--to", "0.06", "--t1", "2", "--t2", "1"}, "--t2 (1) must be greater than --t1 (2)"},
      {{"plan", "--to", "0.06", "--t2", "0"}, "--t2 (0) must be greater than --t1 (0)"},
      {{"plan", "--to", "0.06"}, "give --t2 or --duration"},
      {{"plan", "--to", "0.06", "--t2", "", "--duration", "1"}, "--t2: the value is empty"},
      {{"plan", "--to", "0.06", "--t2", "1", "--duration", "1"}, "either --t2 or --duration"},
      {{"plan", "--to", "0.06", "--duration", "1", "--hold", "-1"}, "--hold (-1) must be >= 0"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", "1", "--rate", "2"}, "--rate"},
      {{"plan", "--to", "1,2,3,4,5,6", "--duration", "1"}, "--to: '1,2,3,4,5,6' has more than 5 values"},
      {{"plan", "--from", "0,0,0,0,0,0", "--to", "1", "--duration", "1"}, "--from"},
      {{"plan", "--to", "0.06", "--duration", "1", "--scalar", "half"}, "--scalar"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Ks=-1"}, "parameter Ks must be > 0"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "b=-0.1"}, "parameter b must be >= 0"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "eta_g=0"}, "parameter eta_g must be in (0, 1]"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Jh=1e-60", "--scalar", "float"},
       "parameter Jh must be > 0 (got 0) when rounded to float"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Kx=1"}, "--set 'Kx=1': unknown parameter 'Kx'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Ks"}, "--set 'Ks': expected KEY=VALUE"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Ks=nan"},
       "--set 'Ks=nan': 'nan' is not a finite"},
      {{"plan", "--to", "0.06", "--duration", "1", "--set", "Ks=1", "Jh=2"}, "Jh=2"},
      {{"plan", "--to", "0.06", "--duration", "1", "--params", "/nonexistent/p.toml"},
       "--params: cannot read '/nonexistent/p.toml'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--params", "/dev/zero"}, "larger than 1 MiB"},
      {{"plan", "--to", "0.06", "--duration", "1", "--params", ""}, "--params: the path is empty"},
      {{"plan", "--to", "0.06", "--duration", "1", "--output", ""}, "--output: the path is empty"},
      {{"params", "--output", ""}, "--output: the path is empty"},
      {{"plan", "--to", "0.06", "--duration", "1", "--params", "/"}, "--params"},
      {{"plan", "--to", "0.06", "--duration", "1", "--rate", "1e9"}, "more than the limit of 1e8"},
      {{"plan", "--to", "0.06", "--duration", "1e300", "--rate", "1e300"}, "more than the limit of 1e8"},
      {{"plan", "--to", "0.06", "--duration", "1e100", "--rate", "1e-100"}, "cannot plan the move"},
      {{"plan", "--to", "0.06", "--duration", "1", "--hold", "1e308", "--t1", "1e308"}, "--duration"},
      {{"plan", "--to", "0.06", "--duration", "1", "--output", "/nonexistent/x.csv"},
       "--output '/nonexistent/x.csv': cannot write in '/nonexistent'"},
      {{"plan", "--to", "0.06", "--duration", "1", "--output", "/"}, "--output '/'"},
      {{"params", "--set", "m=0"}, "parameter m must be > 0"},
      {{"params", "--bogus"}, "--bogus"},
  };
  return cases;
}

TEST(CliErrors, StatusTwoMessageAndNothingOnStdout) {
  for (const auto& c : bad_cases()) {
    std::string shown;
    for (const auto& a : c.args) shown += " '" + a + "'";
    SCOPED_TRACE("flatarm" + shown);
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
  }
}

TEST(CliErrors, OutputFileNotCreatedNorTruncated) {
  const auto dir = scratch_dir();
  const auto fresh = dir / "fresh.csv";
  const auto existing = dir / "existing.csv";
  write_text(existing, "keep me\n");
  for (const auto& c : bad_cases()) {
    if (c.args.empty() || c.args[0] != "plan") continue;
    if (std::find(c.args.begin(), c.args.end(), "--output") != c.args.end()) continue;
    for (const auto& target : {fresh, existing}) {
      auto args = c.args;
      // Before the bad option, so CLI11 sees it whatever comes after.
      args.insert(args.begin() + 1, {"--output", target.string()});
      SCOPED_TRACE(c.message);
      const CliResult r = run_cli(args);
      EXPECT_EQ(r.status, 2);
      EXPECT_EQ(r.out, "");
    }
  }
  EXPECT_FALSE(std::filesystem::exists(fresh));
  EXPECT_EQ(read_text(existing), "keep me\n");
  EXPECT_EQ(entries_in(dir), 1u);  // no temporaries left behind
}

TEST(CliErrors, OutputUnderAFileIsReportedBeforeWriting) {
  const auto dir = scratch_dir();
  write_text(dir / "file", "x");
  const auto target = (dir / "file" / "x.csv").string();
  const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--output", target});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--output '" + target + "': cannot write in"), std::string::npos) << r.err;
  EXPECT_EQ(entries_in(dir), 1u);
}

TEST(CliErrors, FullDiskWhileWritingIsStatus1AndLeavesTheOldFile) {
  const auto dir = scratch_dir();
  const auto target = dir / "move.csv";
  write_text(target, "keep me\n");
  // A file size limit makes write() fail with EFBIG like a full disk (SIGXFSZ ignored).
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;  // the paper's move is ~245 kB
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--output", target.string()});
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old), 0);
  EXPECT_EQ(r.status, 1);  // a resource failure, not bad input
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("write failed"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(target), "keep me\n");
  EXPECT_EQ(entries_in(dir), 1u);
}

TEST(CliErrors, UnwritableDirectoryIsReportedBeforeWriting) {
  const auto dir = scratch_dir();
  const auto ro = dir / "ro";
  std::filesystem::create_directory(ro);
  std::filesystem::permissions(ro, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const auto target = (ro / "x.csv").string();
  const CliResult r = run_cli({"plan", "--to", "0.06", "--duration", "1", "--output", target});
  std::filesystem::permissions(ro, std::filesystem::perms::owner_all);
  if (r.status == 0) GTEST_SKIP() << "running as root: permissions are not enforced";
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--output '" + target + "'"), std::string::npos) << r.err;
  EXPECT_EQ(entries_in(ro), 0u);
}

TEST(CliErrors, HelpGoesToStdoutWithStatusZero) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"plan", "--help"}, {"params", "-h"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
  }
  const CliResult r = run_cli({"plan", "--help"});
  for (const char* opt : {"--from", "--to", "--t1", "--t2", "--duration", "--rate", "--hold", "--params",
                          "--set", "--scalar", "--output"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace flatarm::test
