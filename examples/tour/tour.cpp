// The C++ tour of the README: plan the paper's move (0 -> 0.06 rad in 1 s, Table 1) and sample
// it the way a control loop does. Prints five rows; exit status 0 when the plan succeeded.
#include <cstdio>

#include <flatarm/flatarm.hpp>

int main() {
  const auto params = flatarm::Parameters<double>::table1();  // the paper's Table 1
  flatarm::Generatord gen;                                    // Generatorf for float firmware
  const flatarm::Status st = gen.plan_rest_to_rest(params, 0.0, 0.06, 0.0, 1.0);
  if (!st.ok()) {
    std::fprintf(stderr, "tour: %s\n", flatarm::describe(st.result));
    return 1;
  }
  std::printf("%5s %10s %10s %10s %8s\n", "t", "y", "theta", "alpha", "voltage");
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    flatarm::Sample<double> s;
    gen.sample(t, s);  // every control cycle: noexcept, no allocation
    std::printf("%5.2f %10.6f %10.6f %10.6f %8.4f\n", t, s.y[0], s.x.theta, s.x.alpha, s.x.voltage);
  }
  return 0;
}
