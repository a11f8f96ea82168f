// Replanning mid-move, in the CVODE plant: the plant driven by the old feed-forward up to t_r
// and by the replanned one after it follows the planned link angle to 1e-9 rad across the
// switch (with a target straight on, and with a reversal that flips the Coulomb sign).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "flatarm/replan.hpp"
#include "flatarm/sim/sim.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

struct Switched {
  Generatord before, after;
  double t_r;
  double y(double t) const {
    Sample<double> s{};
    (t < t_r ? before : after).sample(t, s);
    return s.y[0];
  }
};

// The feed-forward of `before` until t_r, then of `after`; breakpoints of both, and t_r (the
// voltage is continuous there, but its slope is not: y^(5) jumps).
sim::Input switched_input(const Switched& sw) {
  sim::Input in;
  in.kind = sim::InputKind::Voltage;
  in.value = [sw](double t) {
    Sample<double> s{};
    (t < sw.t_r ? sw.before : sw.after).sample(t, s);
    return s.x.voltage;
  };
  const sim::Input a = sim::feedforward_input(sw.before), b = sim::feedforward_input(sw.after);
  for (double t : a.breakpoints)
    if (t < sw.t_r) in.breakpoints.push_back(t);
  in.breakpoints.push_back(sw.t_r);
  for (double t : b.breakpoints)
    if (t > sw.t_r) in.breakpoints.push_back(t);
  return in;
}

double max_tracking_error(const Switched& sw, double t_end, double& around_switch) {
  const Parameters<double> p = Parameters<double>::table1();
  std::vector<double> times = sim::sample_times(0.0, t_end, 1000.0);
  for (int k = -50; k <= 50; ++k) times.push_back(sw.t_r + 1e-5 * k);  // dense across the switch
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  sim::Options opt{};
  opt.output_times = times;
  Sample<double> s0{};
  sw.before.sample(0.0, s0);
  const sim::PlantState x0{s0.x.theta, s0.x.theta_dot, s0.x.alpha, s0.x.alpha_dot};
  const sim::Simulation r = sim::simulate(p, switched_input(sw), x0, 0.0, t_end, opt);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error->message);
  double worst = 0;
  around_switch = 0;
  for (const sim::SimSample& s : r.samples) {
    const double e = std::fabs(s.x.theta + s.x.alpha - sw.y(s.t));
    worst = std::fmax(worst, e);
    if (std::fabs(s.t - sw.t_r) <= 5e-4) around_switch = std::fmax(around_switch, e);
  }
  EXPECT_EQ(r.samples.size(), times.size());
  return worst;
}

TEST(ReplanInThePlant, TracksAcrossTheSwitchTo1e9Rad) {
  const Parameters<double> p = Parameters<double>::table1();
  struct Case {
    double target, t_end;
  };
  // Straight on to a farther target; back the other way (theta' reverses after the switch).
  for (const Case c : {Case{1.5, 1.6}, Case{-0.5, 1.8}}) {
    Switched sw{};
    sw.t_r = 0.4;
    ASSERT_TRUE(sw.before.plan_rest_to_rest(p, 0.0, 1.0, 0.0, 1.0).ok());
    sw.after = sw.before;
    ASSERT_TRUE(replan_to_rest(sw.after, sw.t_r, c.target, c.t_end).ok());
    double around = 0;
    const double worst = max_tracking_error(sw, c.t_end + 0.5, around);
    EXPECT_LE(around, 1e-9) << "target " << c.target;
    EXPECT_LE(worst, 1e-9) << "target " << c.target;
    EXPECT_GT(around, 0.0);  // the plant was really integrated there
    std::printf("replan to %.1f rad at t_r = %.1f s: max |y - y*| = %.2e rad (%.2e within 0.5 ms of t_r)\n",
                c.target, sw.t_r, worst, around);
  }
}

}  // namespace
}  // namespace flatarm
