// Built with -fno-exceptions -fno-rtti: the tracker needs neither. Exits 0 when one cycle in
// float and double with the plan's own angles returns the feed-forward.
#include "flatarm/generator.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/tracker.hpp"

template <class S>
int cycle() {
  flatarm::Generator<S> gen;
  if (!gen.plan_rest_to_rest(flatarm::Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok()) return 1;
  flatarm::Tracker<S> t;
  if (t.configure(gen.model(), flatarm::TrackerDesign<S>{}, S(0.06)) != flatarm::TrackerResult::Ok) return 2;
  flatarm::Sample<S> at{};
  gen.sample(S(0.5), at);
  flatarm::TrackerOutput<S> out;
  flatarm::track(gen, t, S(0.5), at.x.theta, at.x.alpha, out);
  const S d = out.voltage - out.feedforward;
  return (d < S(1e-2) && d > -S(1e-2) && out.voltage > S(8)) ? 0 : 3;
}

int main() { return cycle<float>() * 10 + cycle<double>(); }
