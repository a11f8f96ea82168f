// Built with -fno-exceptions -fno-rtti: the generator needs neither. Exits 0 when the paper's
// move, planned and sampled in float and double, gives the symmetric midpoint.
#include "flatarm/flatarm.hpp"

int main() {
  flatarm::Generatord gd;
  flatarm::Generatorf gf;
  if (!gd.plan_rest_to_rest(flatarm::Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok()) return 1;
  if (!gf.plan_rest_to_rest(flatarm::Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok()) return 2;
  flatarm::Sample<double> sd{};
  flatarm::Sample<float> sf{};
  gd.sample(0.5, sd);
  gf.sample(0.5f, sf);
  const double ed = sd.y[0] - 0.03;
  const float ef = sf.y[0] - 0.03f;
  if (ed > 1e-15 || ed < -1e-15) return 3;
  if (ef > 1e-8f || ef < -1e-8f) return 4;
  return sd.x.voltage > 8.4 && sf.x.voltage > 8.4f ? 0 : 5;
}
