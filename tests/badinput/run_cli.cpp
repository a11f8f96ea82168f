#include "run_cli.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace flatarm::test {

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

}  // namespace

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run_cli(const std::string& exe, const CliOptions& o) {
  char tmpl[] = "/tmp/flatarm-cli-io-XXXXXX";
  const char* io_dir = mkdtemp(tmpl);
  CliRun r;
  if (io_dir == nullptr) return r;
  const std::string out_path = o.stdout_path.empty() ? std::string(io_dir) + "/stdout" : o.stdout_path;
  const std::string err_path = std::string(io_dir) + "/stderr";
  std::vector<std::string> storage{exe};
  storage.insert(storage.end(), o.args.begin(), o.args.end());
  std::vector<char*> argv;
  for (auto& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || e < 0 || in < 0 || dup2(out, 1) < 0 || dup2(e, 2) < 0 || dup2(in, 0) < 0) _exit(127);
    if (chdir(o.cwd.c_str()) != 0) _exit(127);
    // Whatever the test runner ignores, the child starts with the default dispositions.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) signal(sig, SIG_DFL);
    if (o.file_size_limit != RLIM_INFINITY) {
      const rlimit fs{o.file_size_limit, o.file_size_limit};
      if (setrlimit(RLIMIT_FSIZE, &fs) != 0) _exit(127);
    }
    if (!kAsan && o.address_space_limit != RLIM_INFINITY) {
      const rlimit as{o.address_space_limit, o.address_space_limit};
      setrlimit(RLIMIT_AS, &as);
    }
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int wstatus = 0;
  rusage ru{};
  bool killed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  while (true) {
    if (wait4(pid, &wstatus, WNOHANG, &ru) == pid) break;
    if (!killed && o.kill_signal != 0 && o.kill_when && o.kill_when()) {
      kill(pid, o.kill_signal);
      killed = true;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      wait4(pid, &wstatus, 0, &ru);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!r.timed_out && WIFEXITED(wstatus)) r.status = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  r.max_rss_kb = ru.ru_maxrss;
  if (o.stdout_path.empty()) r.out = slurp(out_path);
  r.err = slurp(err_path);
  if (o.stdout_path.empty()) std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  rmdir(io_dir);
  return r;
}

CliRun run_cli(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd,
               double timeout_s) {
  CliOptions o{args, cwd};
  o.address_space_limit = rlim_t{1} << 30;
  o.timeout_s = timeout_s;
  return run_cli(exe, o);
}

}  // namespace flatarm::test
