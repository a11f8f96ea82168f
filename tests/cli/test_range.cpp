// Valid, finite inputs whose derived quantities overflow or underflow (m g h, 1/Ks, the motor
// gains, the polynomial's tables, the feed-forward voltage), in double and float, from --set,
// --params and the boundary options: status 2, the quantity named, nothing on stdout, an
// existing --output file untouched. The same parameters plan when the type can hold them.

#include "cli_test.hpp"

namespace flatarm::test {
namespace {

struct RangeCase {
  std::vector<std::string> args;  ///< after "plan"
  const char* message;            ///< must appear in stderr
};

std::vector<RangeCase> range_cases(const std::string& toml) {
  const std::vector<std::string> move{"--to", "0.06", "--duration", "1"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = move;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  return {
      {with({"--set", "m=1e300", "--set", "h=1e10"}), "m g h is out of range"},
      {with({"--scalar", "float", "--set", "m=1e30", "--set", "h=1e10"}),
       "m g h is out of range (overflow or underflow) when rounded to float"},
      {with({"--set", "m=1e-300", "--set", "h=1e-30"}), "m g h is out of range"},
      {with({"--params", toml}), "1/Ks is out of range"},
      {with({"--scalar", "float", "--set", "Ks=1e-40"}), "1/Ks is out of range"},
      {with({"--set", "Ks=1e308", "--set", "JL=1e-30"}), "JL/Ks is out of range"},
      {with({"--set", "Kg=1e200", "--set", "Km=1e200"}), "Kg Km or 1/(eta_g eta_m Kg Km) is out of range"},
      {with({"--scalar", "float", "--set", "eta_g=1e-30", "--set", "eta_m=1e-30"}),
       "Kg Km or 1/(eta_g eta_m Kg Km) is out of range"},
      {with({"--set", "Rm=1e308"}), "Rm/(eta_g eta_m Kg Km) is out of range"},
      {{"--to", "1e307", "--duration", "1"}, "cannot plan the move: the polynomial's derivative tables"},
      {{"--to", "1e37", "--duration", "1", "--scalar", "float"}, "out of range) in float"},
      {{"--from", "0,0,0,0,1e300", "--to", "1", "--duration", "1e3"}, "the polynomial's derivative tables"},
      {{"--to", "1", "--duration", "1", "--set", "Jh=1e308"}, "feed-forward torque, current or voltage"},
      {{"--to", "1", "--duration", "1", "--scalar", "float", "--set", "Jh=3e38"},
       "feed-forward torque, current or voltage of the move overflows in float"},
  };
}

TEST(CliRange, OutOfRangeDerivedQuantitiesAreStatus2AndNamed) {
  const auto dir = scratch_dir();
  const auto toml = dir / "stiff.toml";
  write_text(toml, "# valid, but 1/Ks overflows\nKs = 1e-310\n");
  const auto existing = dir / "existing.csv";
  write_text(existing, "keep me\n");
  for (const RangeCase& c : range_cases(toml.string())) {
    std::string shown;
    for (const auto& a : c.args) shown += " " + a;
    SCOPED_TRACE("flatarm plan" + shown);
    std::vector<std::string> args{"plan"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
    EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
    args.insert(args.begin() + 1, {"--output", existing.string()});
    const CliResult o = run_cli(args);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.out, "");
    // simulate plans the same move first: it refuses it the same way.
    std::vector<std::string> sim = args;
    sim[0] = "simulate";
    const CliResult s = run_cli(sim);
    EXPECT_EQ(s.status, 2);
    EXPECT_EQ(s.out, "");
    EXPECT_NE(s.err.find(c.message), std::string::npos) << "stderr: " << s.err;
  }
  EXPECT_EQ(read_text(existing), "keep me\n");
  EXPECT_EQ(entries_in(dir), 2u);  // no temporaries left behind
}

TEST(CliRange, TheSameMagnitudesPlanWhereTheTypeHoldsThem) {
  // m g h = 1e41 overflows float but not double; the CSV is then all finite numbers.
  const CliResult r = run_cli(
      {"plan", "--to", "0.06", "--duration", "1", "--rate", "10", "--set", "m=1e30", "--set", "h=1e10"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
  EXPECT_EQ(parse_csv<double>(r.out).rows.size(), 11u);
}

}  // namespace
}  // namespace flatarm::test
