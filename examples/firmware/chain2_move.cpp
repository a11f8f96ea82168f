// The two-joint chain of examples/robots/two_link.urdf and two_link.toml, written out as the
// core's description (no file system on the target): the same frames, the tool's 0.2 kg
// merged into the forearm as flatarm_urdf merges a fixed joint.
#include "chain2_move.h"

#include "flatarm/chain/generator.hpp"

namespace {

using flatarm::chain::ChainDescription;
using flatarm::chain::ChainGenerator;
using flatarm::chain::ChainSample;
using flatarm::chain::LinkInertia;
using V3 = flatarm::chain::Vec3<float>;
using M3 = flatarm::chain::Mat3<float>;

/// A body of mass m whose centre is at z (on the link's axis) and diagonal inertia about it.
LinkInertia<float> rod(float m, float z, float ixx, float izz) {
  LinkInertia<float> l;
  l.mass = m;
  l.com = V3(0.f, 0.f, z);
  l.inertia = V3(ixx, ixx, izz).asDiagonal();
  return l;
}

/// Two bodies as one (parallel axes), as for a fixed joint.
LinkInertia<float> merge(const LinkInertia<float>& a, const LinkInertia<float>& b) {
  LinkInertia<float> out;
  out.mass = a.mass + b.mass;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  auto shift = [](float m, const V3& d) {
    return M3(m * (d.squaredNorm() * M3::Identity() - d * d.transpose()));
  };
  out.inertia = a.inertia + shift(a.mass, a.com - out.com) + b.inertia + shift(b.mass, b.com - out.com);
  return out;
}

ChainDescription<float, 2> two_link() {
  ChainDescription<float, 2> d{};
  d.joints[0].origin_p = V3(0.f, 0.f, 0.1f);
  d.joints[0].axis = V3(0.f, 1.f, 0.f);
  d.joints[1].origin_p = V3(0.f, 0.f, 0.3f);
  d.joints[1].axis = V3(0.f, 1.f, 0.f);
  d.links[0] = rod(1.0f, 0.15f, 0.0076f, 0.0002f);
  d.links[1] = merge(rod(0.6f, 0.125f, 0.003185f, 0.00012f), rod(0.2f, 0.27f, 0.0001f, 0.00005f));
  d.drives[0] = {100.0f, 0.012f, 0.05f, 0.2f, 0.03f, 100.0f, 1.2f, 0.9f, 0.9f};
  d.drives[1] = {60.0f, 0.008f, 0.04f, 0.15f, 0.03f, 100.0f, 1.2f, 0.9f, 0.9f};
  d.amplifiers[0] = d.amplifiers[1] = {24.0f, 5.0f};
  d.gravity = V3(0.f, 0.f, -9.81f);
  return d;
}

ChainGenerator<float, 2> generator;

}  // namespace

extern "C" int chain2_plan(void) {
  return generator.plan_rest_to_rest(two_link(), {0.f, 0.f}, {1.f, -0.5f}, 0.f, 1.f).ok() ? 0 : 1;
}

extern "C" void chain2_sample(float t, chain2_values* out) {
  ChainSample<float, 2> s;
  generator.sample(t, s);
  for (int j = 0; j < 2; ++j) {
    out->q[j] = s.y[j][0];
    out->theta[j] = s.x.joints[j].theta;
    out->alpha[j] = s.x.joints[j].alpha;
    out->torque[j] = s.x.joints[j].torque;
    out->voltage[j] = s.x.joints[j].voltage;
  }
}
