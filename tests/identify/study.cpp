// Measures the targets: parameter errors on plants up to 30 % off, the residual vibration of
// the 0.5 s move planned with the identified parameters, and the time an estimate takes.
// Not a test (prints a table): `identify_study [DURATION]`.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "plant.hpp"
#include "simulated.hpp"
#include "strategy.hpp"
#include "study.hpp"

using namespace flatarm;
using namespace flatarm::identify;

namespace {
double residual(const Parameters<double>& planner, const Parameters<double>& plant) {
  compare::Move mv;
  compare::find_move("fast", mv);
  const compare::Strategy s(compare::StrategyKind::Flat, planner, mv, compare::default_gains(planner));
  compare::RunOptions opt;
  const compare::Trace tr = compare::simulate(s, plant, mv.y1, s.end_time() + opt.window, opt);
  return compare::measure(tr, s.end_time(), mv.y2).residual;
}
}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : kDefaultDuration;
  const bool vib = argc > 2 ? std::atoi(argv[2]) != 0 : true;
  const Parameters<double> nominal;
  const double cases[][6] = {
      {0, 0, 0, 0, 0, 0},
      {0.3, -0.3, 0.3, -0.3, 0.3, -0.3},
      {-0.3, 0.3, -0.3, 0.3, -0.3, 0.3},
      {0.3, 0.3, 0.3, 0.3, 0.3, 0.3},
      {-0.3, -0.3, -0.3, -0.3, -0.3, -0.3},
      {-0.2, 0.1, 0.25, -0.15, 0.3, 0.3},
      {0.2, -0.3, -0.1, 0.3, -0.3, -0.3},
      {-0.3, -0.3, 0.3, 0.3, -0.3, 0.3},
  };
  std::printf(
      "case | Ks JL m Jh b fc errors [%%] | max |y-y0| | t_est [s] | resid identified / exact / nominal\n");
  for (const auto& e : cases) {
    const Parameters<double> plant = testing::perturbed(nominal, e);
    const Recording r = testing::simulated_recording(nominal, plant, duration);
    double ymax = 0;
    for (std::size_t k = 0; k < r.size(); ++k) ymax = std::fmax(ymax, std::fabs(r.theta[k] + r.alpha[k]));
    Estimate est;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = estimate(r, nominal, est, error);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!ok) {
      std::printf("failed: %s\n", error.c_str());
      continue;
    }
    std::printf("%+.0f%+.0f%+.0f%+.0f%+.0f%+.0f |", e[0] * 10, e[1] * 10, e[2] * 10, e[3] * 10, e[4] * 10,
                e[5] * 10);
    for (std::size_t k = 0; k < 6; ++k) {
      const double truth = field_value(plant, kEstimated[k]);
      std::printf(" %+.3f(%.3f)", 100 * (est.value[k] / truth - 1), 100 * est.std_error[k] / truth);
    }
    std::printf(" | %.3f | %.3f | motor rows %zu/%zu cond %.3g", ymax, sec, est.fit.motor_rows,
                est.fit.link_rows, est.fit.condition);
    if (vib)
      std::printf(" | %.2e / %.2e / %.2e", residual(est.params, plant), residual(plant, plant),
                  residual(nominal, plant));
    std::printf("\n");
  }
}
