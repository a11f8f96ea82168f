// The planning headers compile and run with -fno-exceptions -fno-rtti.
#include "flatarm/min_time.hpp"
#include "flatarm/replan.hpp"
#include "flatarm/sequence.hpp"
#include "flatarm/sign_changes.hpp"

int main() {
  using namespace flatarm;
  const auto p = Parameters<double>::table1();
  Limits<double> lim{};
  lim.voltage = 15;
  const MinTime<double> mt = min_time_rest_to_rest(p, 0.0, 0.06, lim);
  Generatord gen;
  if (!mt.ok() || !gen.plan_rest_to_rest(p, 0.0, 0.06, 0.0, mt.duration).ok()) return 1;
  if (!replan_to_rest(gen, 0.5 * mt.duration, 0.1, mt.duration * 2).ok()) return 2;
  Sequence<float, 4> seq;
  const Via<float> via[2] = {{0.1f, 1.0f}, {0.0f, 2.0f}};
  if (!seq.plan(Parameters<float>::table1(), 0.0f, 0.0f, via, 2).ok()) return 3;
  Sample<float> s{};
  if (seq.sample(1.5f, s) != Phase::Moving) return 4;
  // The replanned trajectory and the sign-change finder, too.
  Replanned<double> rp;
  if (!replan_to_rest(gen, 0.3 * mt.duration, -0.1, mt.duration * 3, rp).ok()) return 5;
  int changes = 0;
  for_each_sign_change(rp, [&changes](double, int) noexcept { ++changes; });
  return changes >= 0 ? 0 : 6;
}
