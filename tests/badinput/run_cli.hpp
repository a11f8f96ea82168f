#pragma once
// Runs the real `flatarm` executable as a child process: in a given working directory, stdout
// and stderr captured into files outside it, a wall-clock limit, and (without ASan, which
// reserves terabytes of address space) a 1 GiB address-space limit so that "never exhaust
// memory" is enforced, not hoped for.

#include <string>
#include <vector>

namespace flatarm::test {

struct CliRun {
  int status{-1};  ///< exit status; -1 if killed (signal, timeout, rlimit)
  bool timed_out{false};
  std::string out;  ///< everything written to stdout
  std::string err;  ///< everything written to stderr
};

CliRun run_cli(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd,
               double timeout_s = 30.0);

}  // namespace flatarm::test
