// Output files and resources under hostile conditions, on the real `flatarm` executable: a
// process killed mid-write (SIGINT, SIGTERM, SIGHUP) leaves no temporary; a full device
// (/dev/full) or a file-size limit (RLIMIT_FSIZE) is exit 1 with the system's reason, the old
// file intact, nothing on stdout; names up to NAME_MAX work; a symbolic link is written
// through; "-" is stdout for every command; and `simulate`'s peak memory does not grow with
// its row count.

#include <gtest/gtest.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "flatarm/generator.hpp"
#include "flatarm/sim/sim.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;

namespace {

using flatarm::test::slurp;

// The options of run_cli (run_cli.hpp), built from the scratch directory, with a longer limit.
struct Spawn : flatarm::test::CliOptions {
  Spawn(std::vector<std::string> a, const fs::path& dir) : CliOptions(std::move(a), dir.string()) {
    timeout_s = 60;
  }
};
using Child = flatarm::test::CliRun;

Child run(const Spawn& s) { return flatarm::test::run_cli(FLATARM_EXE, s); }

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("flatarm-output-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::map<std::string, std::string> listing(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir))
    m[e.path().filename().string()] = e.is_symlink() ? "<link>" : slurp(e.path());
  return m;
}

/// Size of the command's temporary in `dir` (0 while there is none).
std::uintmax_t temporary_size(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".flatarm-", 0) == 0) return fs::file_size(e.path(), ec);
  return 0;
}

const std::string kKeep = "t,y\nthis file must survive\n";
const std::vector<std::string> kPaper{"plan", "--to", "0.06", "--duration", "1"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& extra) {
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// --- interrupted while writing ---------------------------------------------------------

struct Interrupt {
  int sig;
  const char* command;
};

class Interrupted : public ::testing::TestWithParam<Interrupt> {};

TEST_P(Interrupted, TheTemporaryIsRemovedAndTheOldFileKept) {
  const auto [sig, command] = GetParam();
  const fs::path dir = scratch(std::string("signal-") + command + std::to_string(sig));
  std::ofstream(dir / "big.csv") << kKeep;
  const auto before = listing(dir);
  // 1e7 rows (about 1 GB; simulate 4e6 rows): far from done when the temporary passes 1 MiB,
  // and bounded should the signal not stop it (the timeout then kills it).
  const std::vector<std::string> args =
      std::string(command) == "plan"
          ? with(kPaper, {"--rate", "1e6", "--hold", "9", "-o", "big.csv"})
          : std::vector<std::string>{"simulate", "--to",   "0.06", "--duration", "1",      "--rate",
                                     "1e5",      "--hold", "39",   "-o",         "big.csv"};
  Spawn s{args, dir};
  s.kill_signal = sig;
  s.kill_when = [&dir] { return temporary_size(dir) > (1u << 20); };
  s.timeout_s = 20;
  const Child c = run(s);
  EXPECT_FALSE(c.timed_out);
  EXPECT_EQ(c.signal, sig) << "status " << c.status << ", stderr: " << c.err;  // killed by it, as usual
  EXPECT_TRUE(c.out.empty());
  EXPECT_EQ(listing(dir), before) << "a temporary was left behind or the old file changed";
  fs::remove_all(dir);
}

std::string interrupt_name(const ::testing::TestParamInfo<Interrupt>& i) {
  return std::string(i.param.command) + "_" + sigabbrev_np(i.param.sig);
}

INSTANTIATE_TEST_SUITE_P(Output, Interrupted,
                         ::testing::Values(Interrupt{SIGINT, "plan"}, Interrupt{SIGTERM, "plan"},
                                           Interrupt{SIGHUP, "plan"}, Interrupt{SIGTERM, "simulate"}),
                         interrupt_name);

// --- no space, file-size limit ------------------------------------------------------------

TEST(OutputResources, AFullDeviceIsExitOneWithTheReason) {
  const fs::path dir = scratch("full");
  for (const auto& args :
       {with(kPaper, {"-o", "/dev/full"}),
        std::vector<std::string>{"simulate", "--to", "0.06", "--duration", "1", "-o", "/dev/full"},
        std::vector<std::string>{"params", "-o", "/dev/full"}}) {
    const Child c = run(Spawn{args, dir});
    EXPECT_EQ(c.status, 1) << c.err;
    EXPECT_TRUE(c.out.empty());
    EXPECT_NE(c.err.find("No space left on device"), std::string::npos) << c.err;
  }
  // stdout itself full: the same class of failure.
  Spawn s{kPaper, dir};
  s.stdout_path = "/dev/full";
  const Child c = run(s);
  EXPECT_EQ(c.status, 1) << c.err;
  EXPECT_NE(c.err.find("standard output"), std::string::npos) << c.err;
  EXPECT_TRUE(listing(dir).empty());
  fs::remove_all(dir);
}

TEST(OutputResources, AFileSizeLimitIsExitOneWithTheOldFileKept) {
  const fs::path dir = scratch("fsize");
  std::ofstream(dir / "out.csv") << kKeep;
  const auto before = listing(dir);
  for (const auto& args :
       {with(kPaper, {"-o", "out.csv"}), std::vector<std::string>{"simulate", "--to", "0.06", "--duration",
                                                                  "1", "--rate", "10000", "-o", "out.csv"}}) {
    Spawn s{args, dir};
    s.file_size_limit = 64 * 1024;  // the outputs are ~250 kB and ~2 MB
    const Child c = run(s);
    EXPECT_EQ(c.signal, 0) << "killed by signal " << c.signal << " (SIGXFSZ not ignored?)";
    EXPECT_EQ(c.status, 1) << c.err;
    EXPECT_TRUE(c.out.empty());
    EXPECT_NE(c.err.find("File too large"), std::string::npos) << c.err;
    EXPECT_EQ(listing(dir), before);
  }
  // Through stdout redirected to a file (`> file` under `ulimit -f`).
  Spawn s{kPaper, dir};
  s.stdout_path = (dir / "redirected.csv").string();
  s.file_size_limit = 64 * 1024;
  const Child c = run(s);
  EXPECT_EQ(c.signal, 0);
  EXPECT_EQ(c.status, 1) << c.err;
  EXPECT_NE(c.err.find("standard output"), std::string::npos) << c.err;
  fs::remove_all(dir);
}

// --- names ----------------------------------------------------------------------------------

TEST(OutputNames, ANameOfNameMaxBytesIsWritten) {
  const fs::path dir = scratch("long");
  const std::string name = std::string(NAME_MAX - 4, 'n') + ".csv";
  const Child c = run(Spawn{with(kPaper, {"--rate", "100", "-o", name}), dir});
  EXPECT_EQ(c.status, 0) << c.err;
  const auto files = listing(dir);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files.begin()->first, name);
  EXPECT_EQ(files.begin()->second, run(Spawn{with(kPaper, {"--rate", "100"}), dir}).out);
  fs::remove_all(dir);
}

TEST(OutputNames, ASymbolicLinkIsWrittenThroughToItsTarget) {
  const fs::path dir = scratch("link");
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "real.csv") << kKeep;
  fs::permissions(dir / "sub" / "real.csv", fs::perms(0640));
  fs::create_symlink("sub/real.csv", dir / "link.csv");
  const std::string expected = run(Spawn{with(kPaper, {"--rate", "100"}), dir}).out;
  const Child c = run(Spawn{with(kPaper, {"--rate", "100", "-o", "link.csv"}), dir});
  EXPECT_EQ(c.status, 0) << c.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir / "link.csv"), "sub/real.csv");
  EXPECT_EQ(slurp(dir / "sub" / "real.csv"), expected);
  EXPECT_EQ(fs::status(dir / "sub" / "real.csv").permissions() & fs::perms::all, fs::perms(0640));
  EXPECT_EQ(listing(dir / "sub").size(), 1u);  // no temporary next to the target
  EXPECT_EQ(listing(dir).size(), 2u);
  fs::remove_all(dir);
}

TEST(OutputNames, DashIsStandardOutputForEveryCommand) {
  const fs::path dir = scratch("dash");
  const std::vector<std::string> sim{"simulate", "--to", "0.06", "--duration", "1", "--rate", "100"};
  const std::vector<std::string> quick{"compare", "--quick", "--move",   "paper",
                                       "--param", "Ks",      "--levels", "10"};
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> pairs = {
      {with(kPaper, {"--rate", "100"}), with(kPaper, {"--rate", "100", "-o", "-"})},
      {with(kPaper, {"--rate", "100"}), with(kPaper, {"--rate", "100", "--output", "-"})},
      {sim, with(sim, {"-o", "-"})},
      {{"params"}, {"params", "-o", "-"}},
      {with(quick, {"--csv", "-"}), with(quick, {"--csv", "-"})},
      {quick, with(quick, {"--markdown", "-"})},
  };
  for (const auto& [plain, dash] : pairs) {
    const Child a = run(Spawn{plain, dir}), b = run(Spawn{dash, dir});
    EXPECT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(b.status, 0) << b.err;
    EXPECT_FALSE(b.out.empty());
    EXPECT_EQ(a.out, b.out);
  }
  EXPECT_TRUE(listing(dir).empty()) << "a file named '-' was written";
  fs::remove_all(dir);
}

// --- input files ------------------------------------------------------------------------------

TEST(InputFiles, AFifoThatNeverEndsIsCutAtTheCap) {
  const fs::path dir = scratch("fifo");
  const fs::path fifo = dir / "endless";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);  // the writer learns of the reader's end from EPIPE
  std::thread writer([&fifo] {
    // Non-blocking open (ENXIO until the reader is there), so that a reader that never comes
    // cannot hang the test; then blocking writes until the reader closes its end.
    int fd = -1;
    for (int i = 0; i < 30000 && fd < 0; ++i) {
      fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (fd < 0) return;
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    const std::string chunk(65536, '1');
    while (write(fd, chunk.data(), chunk.size()) > 0) {}
    close(fd);
  });
  const Child c = run(Spawn{with(kPaper, {"--waypoints", "endless"}), dir});
  writer.join();
  EXPECT_EQ(c.status, 2) << c.err;
  EXPECT_TRUE(c.out.empty());
  EXPECT_NE(c.err.find("larger than 1 MiB"), std::string::npos) << c.err;
  fs::remove_all(dir);
}

TEST(InputFiles, AByteOrderMarkIsAcceptedByBothFiles) {
  const fs::path dir = scratch("bom");
  const std::string bom = "\xEF\xBB\xBF";
  std::ofstream(dir / "w.txt") << "0.03@0.5\n";
  std::ofstream(dir / "w-bom.txt") << bom << "0.03@0.5\n";
  std::ofstream(dir / "p.toml") << "Ks = 1.7\n";
  std::ofstream(dir / "p-bom.toml") << bom << "Ks = 1.7\n";
  const Child w = run(Spawn{with(kPaper, {"--rate", "100", "--waypoints", "w.txt"}), dir});
  const Child wb = run(Spawn{with(kPaper, {"--rate", "100", "--waypoints", "w-bom.txt"}), dir});
  EXPECT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(wb.status, 0) << wb.err;
  EXPECT_EQ(w.out, wb.out);
  const Child p = run(Spawn{with(kPaper, {"--rate", "100", "--params", "p.toml"}), dir});
  const Child pb = run(Spawn{with(kPaper, {"--rate", "100", "--params", "p-bom.toml"}), dir});
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(pb.status, 0) << pb.err;
  EXPECT_EQ(p.out, pb.out);
  EXPECT_NE(p.out, run(Spawn{with(kPaper, {"--rate", "100"}), dir}).out);  // the files were read
  fs::remove_all(dir);
}

// --- memory -----------------------------------------------------------------------------------

TEST(OutputResources, SimulatePeakMemoryDoesNotGrowWithTheRowCount) {
  // 2e4 and 1e6 rows. Keeping every sample (as before streaming: ~100 B a row with the
  // output times and references) would add ~100 MB; streaming adds only noise.
  const fs::path dir = scratch("rss");
  auto peak = [&dir](const char* hold) {
    const Child c = run(Spawn{
        {"simulate", "--to", "0.06", "--duration", "1", "--rate", "10000", "--hold", hold, "-o", "/dev/null"},
        dir});
    EXPECT_EQ(c.status, 0) << c.err;
    return c.max_rss_kb;
  };
  const long small = peak("1"), large = peak("99");
  EXPECT_LT(large - small, 16 * 1024)
      << "peak RSS " << small << " kB for 2e4 rows, " << large << " kB for 1e6";
  fs::remove_all(dir);
}

TEST(OutputResources, StreamedSimulateCsvIsTheKeptSimulationToTheBit) {
  // `flatarm simulate --to 0.06 --duration 1 --rate 1000 --hold 1` against the library's
  // simulate() keeping every sample (what the command did before it streamed), field by field.
  const fs::path dir = scratch("bits");
  const Child c =
      run(Spawn{{"simulate", "--to", "0.06", "--duration", "1", "--rate", "1000", "--hold", "1"}, dir});
  ASSERT_EQ(c.status, 0) << c.err;
  const flatarm::Parameters<double> p = flatarm::Parameters<double>::table1();
  flatarm::Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(p, 0.0, 0.06, 0.0, 1.0).ok());
  flatarm::Sample<double> at{};
  g.sample(0.0, at);
  flatarm::sim::Options o;
  for (int k = 0; k <= 2000; ++k)
    o.output_times.push_back(std::fmin(0.0 + static_cast<double>(k) / 1000.0, 2.0));
  const flatarm::sim::Simulation r =
      flatarm::sim::simulate(p, flatarm::sim::feedforward_input(g),
                             {at.x.theta, at.x.theta_dot, at.x.alpha, at.x.alpha_dot}, 0.0, 2.0, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  std::istringstream csv(c.out);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,theta,theta_dot,alpha,alpha_dot,y,voltage,y_ref,error");
  std::size_t k = 0;
  for (; std::getline(csv, line); ++k) {
    ASSERT_LT(k, r.samples.size());
    const flatarm::sim::SimSample& q = r.samples[k];
    g.sample(q.t, at);
    const double y = q.x.theta + q.x.alpha;
    const double expected[] = {q.t, q.x.theta, q.x.theta_dot, q.x.alpha,  q.x.alpha_dot,
                               y,   q.input,   at.y[0],       y - at.y[0]};
    std::istringstream fields(line);
    std::string f;
    for (double e : expected) {
      ASSERT_TRUE(std::getline(fields, f, ','));
      const double v = std::strtod(f.c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&v, &e, sizeof v), 0) << "row " << k << ": " << f << " vs " << e;
    }
  }
  EXPECT_EQ(k, r.samples.size());
  fs::remove_all(dir);
}

}  // namespace
