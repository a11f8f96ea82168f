// `flatarm compare` in-process: a small grid in a fixed order, the same on 1 and 2 threads.
#include <gtest/gtest.h>

#include <string>

#include "cli_test.hpp"

using flatarm::test::run_cli;
using flatarm::test::split;

TEST(CompareCli, SmallGridCsvDeterministic) {
  const std::vector<std::string> args{"compare",  "--move", "fast",  "--param", "fc",
                                      "--levels", "10",     "--csv", "-"};
  auto one = args, two = args;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  const auto a = run_cli(one), b = run_cli(two);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto lines = split(a.out, '\n');
  ASSERT_EQ(lines.size(), 1u + 14u + 1u);  // header, 7 strategies x (exact, fc+10 %), final ""
  EXPECT_EQ(lines[0].rfind("move,y1,y2,duration,param,error_pct,strategy,", 0), 0u);
  EXPECT_EQ(lines[1].rfind("fast,0,0.06,0.5,none,0,flat,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[14].rfind("fast,0,0.06,0.5,fc,10,rigid+ZVD+fb,", 0), 0u) << lines[14];
}

TEST(CompareCli, BadInput) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"compare", "--move", "nope"},
                                               {"compare", "--param", "zz"},
                                               {"compare", "--levels", "-100"},
                                               {"compare", "--set", "Ks=-1"},
                                               {"compare", "--traces", "/tmp/x", "--trace-mismatch", "Ks"},
                                               {"compare", "--dt", "0"}}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args[1];
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("flatarm compare"), std::string::npos) << r.err;
  }
}
