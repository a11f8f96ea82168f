// Measures the targets: parameter errors on plants up to 30 % off, the residual vibration of
// the 0.5 s move planned with the identified parameters, and the time an estimate takes.
// Not a test (prints a table): `identify_study [DURATION] [VIBRATION 0/1] [table | offsets [N]]`.
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <algorithm>
#include <cmath>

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

/// `flat` on the study's three moves: residual / max error, planner `planner`, plant `plant`.
void table_row(const char* label, const Parameters<double>& planner, const Parameters<double>& plant) {
  std::printf("| %s |", label);
  for (const char* name : {"paper", "fast", "large"}) {
    compare::Move mv;
    compare::find_move(name, mv);
    const compare::Strategy s(compare::StrategyKind::Flat, planner, mv, compare::default_gains(planner));
    compare::RunOptions opt;
    const compare::Trace tr = compare::simulate(s, plant, mv.y1, s.end_time() + opt.window, opt);
    const compare::Metrics m = compare::measure(tr, s.end_time(), mv.y2);
    std::printf(" %.1e / %.1e |", m.residual, m.max_error);
  }
  std::printf("\n");
}

/// The fc error and the 0.5 s move's residual over `offsets` positions of the encoder grid
/// (the quantization errors of one recording are a fixed pattern; shifting the grid by a
/// fraction of a count gives another): one line per offset, then the RMS error.
int offsets_study(const Parameters<double>& nominal, const Parameters<double>& plant, double duration,
                  int offsets) {
  const Recording exact = testing::simulated_recording(nominal, plant, duration, 1000, 0.0);
  double sum2 = 0;
  int met = 0;
  for (int o = 0; o < offsets; ++o) {
    Recording r = exact;
    const double q = testing::kCount, ot = q * (o + 0.5) / offsets, oa = q * std::fmod(0.37 * o + 0.1, 1.0);
    for (std::size_t k = 0; k < r.size(); ++k) {
      r.theta[k] = testing::quantize(r.theta[k] + ot, q) - ot;
      r.alpha[k] = testing::quantize(r.alpha[k] + oa, q) - oa;
    }
    Estimate est;
    std::string error;
    if (!estimate(r, nominal, est, error)) {
      std::printf("failed: %s\n", error.c_str());
      continue;
    }
    const double e = 100 * (est.value[5] / plant.fc - 1), res = residual(est.params, plant);
    std::printf("  offset %.3f %.3f counts: fc %+.4f %% (%.4f) | residual %.2e\n", ot / q, oa / q, e,
                100 * est.std_error[5] / plant.fc, res);
    sum2 += e * e;
    met += res <= 1e-4;
  }
  std::printf("  fc error RMS %.4f %%, residual <= 1e-4 rad in %d of %d\n", std::sqrt(sum2 / offsets), met,
              offsets);
  return met;
}

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : kDefaultDuration;
  const bool offsets = argc > 3 && std::string(argv[3]) == "offsets";
  if (argc > 3 && !offsets) {  // identify_study DURATION 0 table: the README row
    const Parameters<double> nominal;
    std::printf("| plant, planner | paper | fast | large |\n|---|---:|---:|---:|\n");
    table_row("Table 1, exact", nominal, nominal);
    for (const auto& e :
         {std::array<double, 6>{0, 0, 0, 0, 0, 0}, std::array<double, 6>{0.3, -0.3, 0.3, -0.3, 0.3, -0.3}}) {
      const double ee[6] = {e[0], e[1], e[2], e[3], e[4], e[5]};
      const Parameters<double> plant = testing::perturbed(nominal, ee);
      Estimate est;
      std::string error;
      if (!estimate(testing::simulated_recording(nominal, plant, duration), nominal, est, error)) return 1;
      table_row(e[0] == 0 ? "Table 1, identified" : "30 % off, identified", est.params, plant);
      if (e[0] != 0) table_row("30 % off, Table 1", nominal, plant);
    }
    return 0;
  }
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
  if (offsets) {  // identify_study DURATION 1 offsets [N]: the encoder grid shifted N times
    const int no = argc > 4 ? std::max(1, std::atoi(argv[4])) : 6;
    int met = 0;
    for (const auto& e : cases) {
      std::printf("%+.0f%+.0f%+.0f%+.0f%+.0f%+.0f\n", e[0] * 10, e[1] * 10, e[2] * 10, e[3] * 10, e[4] * 10,
                  e[5] * 10);
      met += offsets_study(nominal, testing::perturbed(nominal, e), duration, no);
    }
    std::printf("residual <= 1e-4 rad in %d of %d recordings\n", met, no * 8);
    return 0;
  }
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
