#pragma once
// Hand-written chains for the plant's tests (independent of the URDF reader): a planar two-link
// arm in the vertical plane and a spatial six-joint arm with generic axes and inertias.

#include <Eigen/Geometry>
#include <cmath>

#include "flatarm/sim/chain.hpp"

namespace flatarm::sim::test {

inline Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// A solid box's inertia about its centre, rotated by R (a generic, full tensor).
inline Eigen::Matrix3d box(double m, double a, double b, double c, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d d(b * b + c * c, a * a + c * c, a * a + b * b);
  return R * (m / 12.0 * d).asDiagonal() * R.transpose();
}

/// Two links in the x-z plane, both joints about y, q = 0 horizontal.
inline ChainPlant two_link() {
  ChainPlant p;
  p.joints.resize(2);
  p.links.resize(2);
  p.drives.resize(2);
  p.joints[0].axis = Eigen::Vector3d::UnitY();
  p.joints[1].axis = Eigen::Vector3d::UnitY();
  p.joints[1].origin_p = Eigen::Vector3d(0.3, 0, 0);
  p.links[0] = {1.2, Eigen::Vector3d(0.15, 0, 0), box(1.2, 0.3, 0.04, 0.04, Eigen::Matrix3d::Identity())};
  p.links[1] = {0.6, Eigen::Vector3d(0.12, 0, 0.01), box(0.6, 0.25, 0.03, 0.03, Eigen::Matrix3d::Identity())};
  p.drives[0].Ks = 60;
  p.drives[0].Jh = 0.02;
  p.drives[0].b = 0.3;
  p.drives[0].fc = 0.4;
  p.drives[1].Ks = 25;
  p.drives[1].Jh = 0.008;
  p.drives[1].b = 0.1;
  p.drives[1].fc = 0.2;
  return p;
}

/// Six joints with generic origins, rotations and axes, full inertia tensors.
inline ChainPlant six_joint() {
  ChainPlant p;
  const int n = 6;
  p.joints.resize(n);
  p.links.resize(n);
  p.drives.resize(n);
  const Eigen::Vector3d axes[n] = {{0, 0, 1}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0.6, 0, 0.8}};
  const Eigen::Vector3d origins[n] = {{0, 0, 0.1},    {0, 0.05, 0.2}, {0.35, 0, 0},
                                      {0.3, 0.02, 0}, {0.1, 0, 0},    {0.08, 0, 0}};
  const double masses[n] = {3.0, 2.5, 1.8, 1.0, 0.7, 0.3};
  for (int j = 0; j < n; ++j) {
    p.joints[j].origin_R = rpy(0.1 * j, -0.05 * j, 0.07 * j);
    p.joints[j].origin_p = origins[j];
    p.joints[j].axis = axes[j].normalized();
    const double m = masses[j];
    p.links[j] = {m, Eigen::Vector3d(0.05 + 0.02 * j, 0.01 * j, -0.02),
                  box(m, 0.2, 0.06, 0.05, rpy(0.3, 0.2 * j, 0.1))};
    p.drives[j].Ks = 400.0 / (j + 1);
    p.drives[j].Jh = 0.05 / (j + 1);
    p.drives[j].b = 0.5 / (j + 1);
    p.drives[j].fc = 0.8 / (j + 1);
  }
  return p;
}

/// The chain without friction (b = fc = 0): conservative under zero torque.
inline ChainPlant frictionless(ChainPlant p) {
  for (auto& d : p.drives) d.b = d.fc = 0;
  return p;
}

}  // namespace flatarm::sim::test

namespace flatarm::sim::test {

/// The plant's chain as the core's description (for the chain generator).
template <int N>
chain::ChainDescription<double, N> description(const ChainPlant& p) {
  chain::ChainDescription<double, N> d{};
  for (int j = 0; j < N; ++j) {
    const auto u = static_cast<std::size_t>(j);
    d.joints[j] = p.joints[u];
    d.links[j] = p.links[u];
    d.drives[j] = p.drives[u];
  }
  d.gravity = p.gravity;
  return d;
}

}  // namespace flatarm::sim::test
