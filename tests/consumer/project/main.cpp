// A user's project: plans the paper's move with the installed header-only package.
#include <cmath>
#include <cstdio>

#include <flatarm/flatarm.hpp>

int main() {
  flatarm::Generatord gen;
  if (!gen.plan_rest_to_rest(flatarm::Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok()) return 1;
  flatarm::Sample<double> s{};
  gen.sample(0.5, s);
  const bool ok = std::fabs(s.y[0] - 0.03) < 1e-15 && s.x.voltage > 8.4;
  std::printf("consumer: y(0.5) = %.17g %s\n", s.y[0], ok ? "ok" : "WRONG");
  if (ok) std::printf("consumer: y(0.5) = 0.03 ok\n");
  return ok ? 0 : 1;
}
