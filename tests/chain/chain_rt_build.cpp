// Built with -fno-exceptions -fno-rtti: the chain generator needs neither. Exits 0 when the
// one-joint chain of the paper's arm gives the single-link generator's midpoint voltage, in
// float and double, and a two-joint chain samples finite numbers.
#include "flatarm/chain/generator.hpp"
#include "flatarm/generator.hpp"

template <class S>
int check(S tol) {
  flatarm::Generator<S> single;
  flatarm::chain::ChainGenerator<S, 1> one;
  const auto p = flatarm::Parameters<S>::table1();
  if (!single.plan_rest_to_rest(p, S(0), S(0.06), S(0), S(1)).ok()) return 1;
  if (!one.plan_rest_to_rest(flatarm::chain::single_link(p), {S(0)}, {S(0.06)}, S(0), S(1)).ok()) return 2;
  flatarm::Sample<S> a{};
  flatarm::chain::ChainSample<S, 1> b{};
  single.sample(S(0.3), a);
  one.sample(S(0.3), b);
  const S diff = a.x.voltage - b.x.joints[0].voltage;
  if (diff > tol || diff < -tol) return 3;
  flatarm::chain::ChainDescription<S, 2> d{};
  d.links[0].mass = d.links[1].mass = S(1);
  d.links[1].com = flatarm::chain::Vec3<S>(S(0), S(0), S(0.2));
  d.joints[1].origin_p = flatarm::chain::Vec3<S>(S(0), S(0), S(0.3));
  d.joints[0].axis = d.joints[1].axis = flatarm::chain::Vec3<S>(S(0), S(1), S(0));
  flatarm::chain::ChainGenerator<S, 2> two;
  if (!two.plan_rest_to_rest(d, {S(0), S(0)}, {S(1), S(-1)}, S(0), S(1)).ok()) return 4;
  flatarm::chain::ChainSample<S, 2> c{};
  two.sample(S(0.4), c);
  const S v = c.x.joints[1].voltage;
  return (v == v && v - v == S(0)) ? 0 : 5;
}

int main() {
  if (const int r = check<double>(1e-12)) return r;
  if (const int r = check<float>(1e-4f)) return 10 + r;
  return 0;
}
