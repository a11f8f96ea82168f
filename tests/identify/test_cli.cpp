// `flatarm identify` end to end (in-process): the experiment file, an estimate that --params
// reads back, and every bad-data case: exit 2, a message naming the problem, nothing on
// stdout, no output file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "cli_test.hpp"
#include "scratch_dir.hpp"
#include "params_io.hpp"
#include "simulated.hpp"

namespace flatarm::identify::testing {
namespace {

namespace fs = std::filesystem;

class IdentifyCli : public ScratchDirTest {
 protected:
  IdentifyCli() : ScratchDirTest("flatarm-identify-test-") {}
  static std::string csv(const Recording& r, const std::string& header = "t,voltage,theta,alpha") {
    std::ostringstream os;
    os.precision(17);
    os << header << "\n";
    for (std::size_t k = 0; k < r.size(); ++k)
      os << r.t[k] << ',' << r.voltage[k] << ',' << r.theta[k] << ',' << r.alpha[k] << "\n";
    return os.str();
  }
  /// Runs identify on `text` and checks the bad-data contract; returns stderr.
  std::string expect_rejected(const std::string& text) {
    const std::string data = write("bad.csv", text), out = path("out.toml");
    const auto r = test::run_cli({"identify", data, "--output", out});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
    return r.err;
  }
};

Recording small_good() {
  Recording r;
  for (int k = 0; k < 400; ++k) {
    r.t.push_back(k * 1e-3);
    r.voltage.push_back(0);
    r.theta.push_back(std::sin(k * 1e-2));
    r.alpha.push_back(0.1 * std::sin(k * 3e-2));
  }
  return r;
}

TEST_F(IdentifyCli, ExperimentFile) {
  const auto r = test::run_cli({"identify", "--experiment", "--duration", "2", "--rate", "500"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto c = test::parse_csv<double>(r.out);
  EXPECT_EQ(c.header, "t,voltage");
  ASSERT_EQ(c.rows.size(), 1000u);
  double vmax = 0;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    EXPECT_NEAR(c.rows[k][0], k / 500.0, 1e-12);
    vmax = std::fmax(vmax, std::fabs(c.rows[k][1]));
  }
  EXPECT_EQ(vmax, 15.0);
  const auto d = test::run_cli({"identify", "--experiment"});
  ASSERT_EQ(d.status, 0);
  EXPECT_EQ(test::parse_csv<double>(d.out).rows.size(), static_cast<std::size_t>(kDefaultDuration * 1000));
  EXPECT_EQ(test::run_cli({"identify", "--experiment", "--duration", "-1"}).status, 2);
  EXPECT_EQ(test::run_cli({"identify", "--experiment", "--set", "vmax=5"}).status, 2);
}

// The estimate, written as a parameter file: `flatarm params --params` reads it back to the
// same values, the estimated keys carry their standard error, the rest is the nominal file.
TEST_F(IdentifyCli, EstimateReadsBack) {
  const Parameters<double> nominal;
  const double e[6] = {0.15, -0.1, 0.2, -0.2, 0.1, -0.1};
  const Parameters<double> plant = perturbed(nominal, e);
  const std::string data = write("rec.csv", csv(simulated_recording(nominal, plant, kDefaultDuration)));
  const std::string out = path("id.toml");
  const auto r = test::run_cli({"identify", data, "--output", out, "--set", "imax=2.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("motor equation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left out"), std::string::npos) << r.err;
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# identified from " + data + ": standard error"), std::string::npos) << text;
  const auto back = test::run_cli({"params", "--params", out});
  ASSERT_EQ(back.status, 0) << back.err;
  ParameterSet<double> ps;
  std::string error;
  ASSERT_TRUE(cli::load_toml(back.out, "back", ps, error)) << error;
  const Parameters<double>& p = ps.arm;
  for (const Field f : kEstimated)
    EXPECT_NEAR(field_value(p, f) / field_value(plant, f), 1.0,
                f == Field::Ks || f == Field::JL || f == Field::m ? 0.01 : 0.05)
        << field_name(f);
  EXPECT_EQ(ps.amplifier.imax, 2.5);
  EXPECT_EQ(p.h, nominal.h);
  EXPECT_EQ(p.Rm, nominal.Rm);
}

TEST_F(IdentifyCli, ExtraColumnsAndOrderDoNotMatter) {
  // Columns permuted and one extra: the same estimate as the plain file.
  const Parameters<double> nominal;
  const Recording rec = simulated_recording(nominal, nominal, kDefaultDuration);
  std::ostringstream os;
  os.precision(17);
  os << "alpha, extra ,theta,t,voltage\n";
  for (std::size_t k = 0; k < rec.size(); ++k)
    os << rec.alpha[k] << ",x," << rec.theta[k] << ',' << rec.t[k] << ',' << rec.voltage[k] << "\n";
  const auto a = test::run_cli({"identify", write("rec.csv", csv(rec))});
  const auto b = test::run_cli({"identify", write("rec.csv", os.str())});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out.substr(a.out.find("\nm = ")), b.out.substr(b.out.find("\nm = ")));
}

TEST_F(IdentifyCli, MissingColumn) {
  EXPECT_NE(expect_rejected("t,voltage,theta\n0,0,0\n").find("missing column 'alpha'"), std::string::npos);
}
TEST_F(IdentifyCli, DuplicateColumn) {
  EXPECT_NE(expect_rejected("t,voltage,theta,alpha,theta\n0,0,0,0,0\n").find("duplicate column 'theta'"),
            std::string::npos);
}
TEST_F(IdentifyCli, NonNumericCell) {
  std::string text = csv(small_good());
  text.replace(text.find("\n0.01,"), 6, "\nabc,");
  const std::string err = expect_rejected(text);
  EXPECT_NE(err.find("is not a number"), std::string::npos) << err;
}
TEST_F(IdentifyCli, NonIncreasingTime) {
  Recording r = small_good();
  r.t[100] = r.t[99];
  const std::string err = expect_rejected(csv(r));
  EXPECT_NE(err.find("strictly increasing"), std::string::npos) << err;
  EXPECT_NE(err.find(":102:"), std::string::npos) << err;  // header is line 1
}
TEST_F(IdentifyCli, TooFewSamples) {
  Recording r = small_good();
  for (auto* v : {&r.t, &r.voltage, &r.theta, &r.alpha}) v->resize(50);
  EXPECT_NE(expect_rejected(csv(r)).find("at least"), std::string::npos);
}
TEST_F(IdentifyCli, NaNAndInfinity) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    std::string text = csv(small_good());
    const std::size_t at = text.find('\n', text.find('\n') + 1) + 1;  // third line
    text.insert(text.find(',', at) + 1, std::string(bad) + "0");
    text.erase(text.find(',', at) + 1 + std::string(bad).size(), 1);
    const std::string err = expect_rejected(text);
    EXPECT_TRUE(err.find("not finite") != std::string::npos || err.find("not a number") != std::string::npos)
        << bad << ": " << err;
  }
}
TEST_F(IdentifyCli, EmptyAndMissingFile) {
  EXPECT_NE(expect_rejected("").find("empty"), std::string::npos);
  const auto r = test::run_cli({"identify", path("nonexistent.csv")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
}
TEST_F(IdentifyCli, MotorNeverSlid) {
  // 0 V, the link released from 0.3 rad: it rings on a motor that static friction holds.
  const Parameters<double> p;
  Recording r;
  for (int k = 0; k < 4000; ++k) r.t.push_back(k * 1e-3), r.voltage.push_back(0);
  sim::Options opt;
  opt.output_times = r.t;
  const sim::Simulation s = sim::simulate(p, recorded_voltage(r), {0, 0, 0.3, 0}, 0, r.t.back(), opt);
  ASSERT_TRUE(s.ok());
  for (const auto& q : s.samples)
    r.theta.push_back(quantize(q.x.theta, kCount)), r.alpha.push_back(quantize(q.x.alpha, kCount));
  const std::string err = expect_rejected(csv(r));
  EXPECT_NE(err.find("the motor never slid"), std::string::npos) << err;
  EXPECT_NE(err.find("Jh, b, fc and Ks cannot be estimated"), std::string::npos) << err;
}
TEST_F(IdentifyCli, MotorSlidOneWayOnly) {
  Recording r = small_good();
  for (std::size_t k = 0; k < r.size(); ++k) r.theta[k] = 2.0 * r.t[k];
  const std::string err = expect_rejected(csv(r));
  EXPECT_NE(err.find("only forward"), std::string::npos) << err;
}
TEST_F(IdentifyCli, LinkNeverMoved) {
  Recording r = small_good();
  for (double& a : r.alpha) a = 0;
  const std::string err = expect_rejected(csv(r));
  EXPECT_NE(err.find("the link never moved"), std::string::npos) << err;
  EXPECT_NE(err.find("Ks, JL and m cannot be estimated"), std::string::npos) << err;
}
// An input that never ends (a device) or is too large: refused once the cap is read.
TEST_F(IdentifyCli, EndlessInputIsCapped) {
  Recording r;
  std::string error;
  EXPECT_FALSE(read_recording("/dev/zero", r, error, std::size_t(1) << 20));
  EXPECT_NE(error.find("larger than 1048576 bytes"), std::string::npos) << error;
  const std::string data = write("big.csv", csv(small_good()));
  EXPECT_FALSE(read_recording(data, r, error, 1000));
  EXPECT_NE(error.find("refusing to read further"), std::string::npos) << error;
  EXPECT_TRUE(read_recording(data, r, error)) << error;
}

TEST_F(IdentifyCli, PlotIsWrittenWithTheParameterFile) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const Parameters<double> nominal;
  const std::string data = write("rec.csv", csv(simulated_recording(nominal, nominal, 12.0)));
  const auto r = test::run_cli({"identify", data, "--output", path("id.toml"), "--plot", path("fit.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(path("fit.png")));
  std::ifstream png(path("fit.png"), std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 3);  // no temporaries left
}

// The plot's name never enters gnuplot's script: a quote and a gnuplot command in it give a
// file of that name and run nothing. "-" is stdout. A plot that cannot be written is refused
// before any work, with no parameter file made.
TEST_F(IdentifyCli, PlotNamesAreDataNotScript) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const Parameters<double> nominal;
  const std::string data = write("rec.csv", csv(simulated_recording(nominal, nominal, 12.0)));
  const std::string hostile = path("fit'; system('touch pwned'); '.png");
  auto r = test::run_cli({"identify", data, "--output", path("id.toml"), "--plot", hostile});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(hostile));
  EXPECT_FALSE(fs::exists(path("pwned")));
  EXPECT_FALSE(fs::exists(fs::current_path() / "pwned"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 3);  // rec, id, plot
  r = test::run_cli({"identify", data, "--output", path("id2.toml"), "--plot", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_GT(r.out.size(), 8u);
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
  EXPECT_TRUE(fs::exists(path("id2.toml")));
  r = test::run_cli({"identify", data, "--plot", "-"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
  r = test::run_cli({"identify", data, "--output", path("id3.toml"), "--plot", path("missing/fit.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--plot"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(fs::exists(path("id3.toml")));
}

TEST_F(IdentifyCli, OptionMisuse) {
  EXPECT_EQ(test::run_cli({"identify"}).status, 2);
  EXPECT_EQ(test::run_cli({"identify", "--experiment", "x.csv"}).status, 2);
  EXPECT_EQ(test::run_cli({"identify", "x.csv", "--duration", "3"}).status, 2);
}

}  // namespace
}  // namespace flatarm::identify::testing
