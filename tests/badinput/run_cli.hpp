#pragma once
// Runs the real `flatarm` executable as a child process: in a given working directory, stdin
// from /dev/null, stdout and stderr captured into files outside it (or stdout to a given
// file), the default dispositions of the signals a test runner may ignore, a wall-clock limit,
// and optionally a file-size limit, a signal sent while it runs, and (without ASan, which
// reserves terabytes of address space) an address-space limit so that "never exhaust memory"
// is enforced, not hoped for.

#include <sys/resource.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace flatarm::test {

struct CliRun {
  int status{-1};  ///< exit status; -1 if killed (signal, timeout, rlimit)
  int signal{0};   ///< the signal that ended it, 0 when it exited
  bool timed_out{false};
  long max_rss_kb{0};  ///< peak resident set size of the child
  std::string out;     ///< everything written to stdout (empty when stdout_path is set)
  std::string err;     ///< everything written to stderr
};

struct CliOptions {
  CliOptions(std::vector<std::string> a, std::string dir) : args(std::move(a)), cwd(std::move(dir)) {}
  std::vector<std::string> args;
  std::string cwd;
  std::string stdout_path;  ///< empty: captured into CliRun::out
  rlim_t file_size_limit{RLIM_INFINITY};
  rlim_t address_space_limit{RLIM_INFINITY};  ///< not applied under ASan
  int kill_signal{0};
  std::function<bool()> kill_when;  ///< polled while the child runs; true: send kill_signal
  double timeout_s{30.0};
};

CliRun run_cli(const std::string& exe, const CliOptions& o);

/// The whole content of a file (empty if it cannot be read).
std::string slurp(const std::string& path);

/// The bad-input runs: a 1 GiB address-space limit.
CliRun run_cli(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd,
               double timeout_s = 30.0);

}  // namespace flatarm::test
