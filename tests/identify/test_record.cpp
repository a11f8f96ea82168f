// `flatarm identify --record` (in-process): experiment -> record -> identify recovers the
// simulated plant; the recording equals the library's simulation; encoders as `flatarm
// simulate --control tracking` reads them; every bad input gives exit 2, a message naming the
// problem, nothing on stdout and no output file; a solver failure gives exit 1.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "cli_test.hpp"
#include "scratch_dir.hpp"
#include "flatarm/sim/sampled.hpp"
#include "params_io.hpp"
#include "simulated.hpp"

namespace flatarm::identify::testing {
namespace {

namespace fs = std::filesystem;

std::string g17(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

class IdentifyRecord : public ScratchDirTest {
 protected:
  IdentifyRecord() : ScratchDirTest("flatarm-record-test-") {}
  /// The experiment file of `seconds` s (flatarm identify --experiment).
  std::string experiment(double seconds) {
    const std::string out = path("exp.csv");
    const auto r = test::run_cli({"identify", "--experiment", "--duration", g17(seconds), "--output", out});
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }
  /// Runs --record on `args` (after the experiment file) into rec.csv; the parsed rows.
  test::Csv<double> record(const std::string& exp, std::vector<std::string> args) {
    std::vector<std::string> all{"identify", "--record", exp, "--output", path("rec.csv")};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = test::run_cli(all);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    std::ifstream in(path("rec.csv"));
    std::stringstream text;
    text << in.rdbuf();
    return test::parse_csv<double>(text.str());
  }
  /// The bad-input contract; returns stderr.
  std::string expect_status(std::vector<std::string> args, int status = 2) {
    const std::string out = path("out.csv");
    args.insert(args.begin(), "identify");
    args.push_back("--output");
    args.push_back(out);
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
    return r.err;
  }
  std::string expect_rejected(const std::string& text) {
    return expect_status({"--record", write("bad.csv", text)});
  }
};

/// An excitation file with `n` rows at 1 kHz of `volts`.
std::string excitation(std::size_t n, double volts = 1.0) {
  std::ostringstream os;
  os << "t,voltage\n";
  for (std::size_t k = 0; k < n; ++k) os << static_cast<double>(k) / 1000 << ',' << volts << "\n";
  return os.str();
}

// The workflow of docs/identify.md on a plant 30 % off in every estimated parameter: the
// estimate meets the targets (Ks, JL, m within 1 %; Jh, b, fc within 5 %).
TEST_F(IdentifyRecord, ExperimentRecordIdentifyRecoversThePlant) {
  const Parameters<double> nominal;
  const double e[6] = {0.3, -0.3, 0.3, -0.3, 0.3, -0.3};
  const Parameters<double> plant = perturbed(nominal, e);
  std::vector<std::string> sets;
  for (const Field f : kEstimated) {
    sets.push_back("--plant-set");
    sets.push_back(std::string(field_name(f)) + "=" + g17(field_value(plant, f)));
  }
  const test::Csv<double> rec = record(experiment(6.0), sets);
  EXPECT_EQ(rec.header, "t,voltage,theta,alpha");
  ASSERT_EQ(rec.rows.size(), 6000u);
  const auto r = test::run_cli({"identify", path("rec.csv"), "--output", path("id.toml")});
  ASSERT_EQ(r.status, 0) << r.err;
  ParameterSet<double> ps;
  std::string error;
  ASSERT_TRUE(cli::load_toml_file(path("id.toml"), ps, error)) << error;
  for (const Field f : kEstimated)
    EXPECT_NEAR(field_value(ps.arm, f) / field_value(plant, f), 1.0,
                f == Field::Ks || f == Field::JL || f == Field::m ? 0.01 : 0.05)
        << field_name(f);
}

// Exact encoders (0 counts): the recording is the library's simulation of the same plant to
// the bit (sim::simulate, default tolerances), and tests/identify/simulated.hpp's recording
// (rtol 1e-9 instead of 1e-10) within 1e-6 rad. 4096 counts: each angle is the exact one
// quantized (sim::quantize).
TEST_F(IdentifyRecord, RecordingIsTheLibrarysSimulation) {
  const Parameters<double> nominal;
  const double e[6] = {-0.2, 0.2, -0.1, 0.25, -0.15, 0.3};
  const Parameters<double> plant = perturbed(nominal, e);
  const std::string exp = experiment(3.0);
  std::vector<std::string> sets;
  for (const Field f : kEstimated) {
    sets.push_back("--plant-set");
    sets.push_back(std::string(field_name(f)) + "=" + g17(field_value(plant, f)));
  }
  std::vector<std::string> exact = sets;
  exact.push_back("--encoder-counts");
  exact.push_back("0");
  const test::Csv<double> a = record(exp, exact);
  const test::Csv<double> q = record(exp, sets);  // default 4096 counts
  const Recording lib = simulated_recording(nominal, plant, 3.0, 1000, 0);
  ASSERT_EQ(a.rows.size(), lib.size());
  ASSERT_EQ(q.rows.size(), lib.size());
  sim::Options opt;
  opt.output_times = lib.t;
  const sim::Simulation s = sim::simulate(plant, recorded_voltage(lib), {}, 0.0, lib.t.back(), opt);
  ASSERT_TRUE(s.ok()) << s.error->message;
  double worst = 0;
  for (std::size_t k = 0; k < lib.size(); ++k) {
    ASSERT_EQ(a.rows[k][0], lib.t[k]);
    ASSERT_EQ(a.rows[k][1], lib.voltage[k]);
    ASSERT_EQ(a.rows[k][2], s.samples[k].x.theta) << k;
    ASSERT_EQ(a.rows[k][3], s.samples[k].x.alpha) << k;
    ASSERT_EQ(q.rows[k][2], sim::quantize(a.rows[k][2], 4096)) << k;
    ASSERT_EQ(q.rows[k][3], sim::quantize(a.rows[k][3], 4096)) << k;
    worst = std::fmax(
        worst, std::fmax(std::fabs(a.rows[k][2] - lib.theta[k]), std::fabs(a.rows[k][3] - lib.alpha[k])));
  }
  EXPECT_LT(worst, 1e-6);
  double moved = 0;
  for (const auto& row : a.rows) moved = std::fmax(moved, std::fabs(row[2]));
  EXPECT_GT(moved, 0.1);  // the arm moved: the comparison is not of zeros
}

// --noise and --seed as simulate --control tracking: per sample, theta then alpha, white
// noise from the seed before quantization (sim::Measurement). Another seed, other noise.
TEST_F(IdentifyRecord, NoiseIsSeeded) {
  const std::string exp = experiment(1.0);
  const test::Csv<double> exact = record(exp, {"--encoder-counts", "0"});
  const test::Csv<double> n = record(exp, {"--noise", "1e-3", "--seed", "7"});
  const test::Csv<double> m = record(exp, {"--noise", "1e-3", "--seed", "8"});
  ASSERT_EQ(exact.rows.size(), n.rows.size());
  sim::Measurement measure(4096, 1e-3, 7);
  double sum2 = 0, differ = 0;
  for (std::size_t k = 0; k < n.rows.size(); ++k) {
    ASSERT_EQ(n.rows[k][2], measure(exact.rows[k][2])) << k;
    ASSERT_EQ(n.rows[k][3], measure(exact.rows[k][3])) << k;
    sum2 += std::pow(n.rows[k][2] - exact.rows[k][2], 2) + std::pow(n.rows[k][3] - exact.rows[k][3], 2);
    differ += n.rows[k][2] != m.rows[k][2];
  }
  // Noise 1e-3 rad plus the quantization's uniform error (step 1.53e-3 rad, variance step^2/12).
  const double step = 2 * 3.14159265358979323846 / 4096;
  EXPECT_NEAR(std::sqrt(sum2 / (2.0 * n.rows.size())), std::sqrt(1e-6 + step * step / 12), 1e-4);
  EXPECT_GT(differ, 0.5 * n.rows.size());
}

TEST_F(IdentifyRecord, BadExcitation) {
  EXPECT_NE(expect_rejected("t,volts\n0,0\n").find("missing column 'voltage'"), std::string::npos);
  EXPECT_NE(expect_rejected("").find("empty"), std::string::npos);
  std::string text = excitation(300);
  text.replace(text.find("\n0.101,"), 7, "\n0.1,");
  std::string err = expect_rejected(text);
  EXPECT_NE(err.find("strictly increasing"), std::string::npos) << err;
  text = excitation(300);
  text.replace(text.find("\n0.1,1"), 6, "\n0.1,nan");
  err = expect_rejected(text);
  EXPECT_NE(err.find("not finite"), std::string::npos) << err;
  err = expect_rejected(excitation(150));
  EXPECT_NE(err.find("at least 200"), std::string::npos) << err;
  err = expect_rejected(excitation(300, 1e6));
  EXPECT_NE(err.find("exceeds the amplifier limit vmax = 15 V"), std::string::npos) << err;
  err = expect_rejected(excitation(300, -15.5));
  EXPECT_NE(err.find("vmax"), std::string::npos) << err;
  text = excitation(300) + "4000,0\n";
  err = expect_rejected(text);
  EXPECT_NE(err.find("at most 3600 s"), std::string::npos) << err;
  // The amplifier limit is the plant's: raised, the same file is accepted.
  EXPECT_EQ(test::run_cli({"identify", "--record", write("hi.csv", excitation(300, 16)), "--plant-set",
                           "vmax=20", "--output", path("hi.out")})
                .status,
            0);
}

TEST_F(IdentifyRecord, BadOptions) {
  const std::string exp = write("exp.csv", excitation(300));
  std::string err = expect_status({"--record", exp, "data.csv"});
  EXPECT_NE(err.find("--record takes no recording"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--experiment"});
  EXPECT_NE(err.find("--experiment"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--plant-set", "nope=1"});
  EXPECT_NE(err.find("--plant-set"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--plant-set", "Ks=-1"});
  EXPECT_NE(err.find("Ks"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--plant-params", path("none.toml")});
  EXPECT_NE(err.find("--plant-params"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--encoder-counts", "1.5"});
  EXPECT_NE(err.find("--encoder-counts"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--noise", "-1"});
  EXPECT_NE(err.find("--noise"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--seed", "x"});
  EXPECT_NE(err.find("--seed"), std::string::npos) << err;
  err = expect_status({"--record", exp, "--duration", "3"});
  EXPECT_NE(err.find("--duration"), std::string::npos) << err;
  err = expect_status({"--record", path("missing.csv")});
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
  err = expect_status({"data.csv", "--noise", "1e-3"});
  EXPECT_NE(err.find("go with --record"), std::string::npos) << err;
}

// A plant the solver cannot integrate within its step limit: exit 1 with CVODE's message.
TEST_F(IdentifyRecord, SolverFailure) {
  const std::string err =
      expect_status({"--record", write("exp.csv", excitation(300, 15)), "--plant-set", "Ks=1e12"}, 1);
  EXPECT_NE(err.find("CVODE"), std::string::npos) << err;
}

}  // namespace
}  // namespace flatarm::identify::testing
