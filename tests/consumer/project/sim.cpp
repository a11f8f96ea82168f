// A user's project: drives the installed reference plant (flatarm::sim, CVODE) with the
// feed-forward of the paper's move and checks that the simulated link angle follows the plan.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <flatarm/flatarm.hpp>
#include <flatarm/sim/sim.hpp>

int main() {
  const auto params = flatarm::Parameters<double>::table1();
  flatarm::Generatord gen;
  if (!gen.plan_rest_to_rest(params, 0.0, 0.06, 0.0, 1.0).ok()) return 1;
  flatarm::Sample<double> start{};
  gen.sample(0.0, start);

  flatarm::sim::Options options;
  options.output_times = flatarm::sim::sample_times(0.0, 2.0, 1000.0);
  const flatarm::sim::PlantState x0{start.x.theta, start.x.theta_dot, start.x.alpha, start.x.alpha_dot};
  const auto run =
      flatarm::sim::simulate(params, flatarm::sim::feedforward_input(gen), x0, 0.0, 2.0, options);
  if (!run.ok()) {
    std::printf("consumer_sim: %s\n", run.error->message.c_str());
    return 1;
  }
  // The plan's y against the plant's theta + alpha at every output time.
  double max_error = 0.0;
  for (const auto& s : run.samples) {
    flatarm::Sample<double> ref{};
    gen.sample(s.t, ref);
    max_error = std::max(max_error, std::fabs(s.x.theta + s.x.alpha - ref.y[0]));
  }
  const auto& last = run.samples.back();
  const bool ok = run.samples.size() == 2001 && max_error < 1e-9 &&
                  std::fabs(last.x.theta + last.x.alpha - 0.06) < 1e-9 && last.x.theta_dot == 0.0;
  std::printf("consumer_sim: max |y - y_ref| = %.3g rad over %zu samples, %ld CVODE steps %s\n", max_error,
              run.samples.size(), run.stats.steps, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
