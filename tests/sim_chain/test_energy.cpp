// The free chain without friction conserves its mechanical energy (computed from each body's
// velocity, not from the mass matrix the plant integrates with); the mass matrix matches the
// kinetic energy and the Newton-Euler pass matches a finite difference of the Lagrangian.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chain_examples.hpp"

namespace flatarm::sim {
namespace {

std::vector<PlantState> excited(int n) {
  std::vector<PlantState> x(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    x[static_cast<std::size_t>(j)] = {0.3 - 0.2 * j, 0.5 * (j % 2 ? -1 : 1), 0.02 * (j + 1), -0.1};
  return x;
}

void expect_conserved(const ChainPlant& plant, double t_end, double tol) {
  const int n = plant.size();
  Options o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.output_times = sample_times(0, t_end, 200);
  const ChainSimulation r = simulate_chain(
      plant, constant_chain_input(InputKind::Torque, std::vector<double>(n, 0.0)), excited(n), 0, t_end, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  ASSERT_EQ(r.samples.size(), o.output_times.size());
  const double e0 = chain_energy(plant, r.samples.front().x);
  double worst = 0, swing = 0;
  for (const ChainSample& s : r.samples) {
    worst = std::fmax(worst, std::fabs(chain_energy(plant, s.x) - e0));
    swing = std::fmax(swing, std::fabs(s.x[0].alpha - r.samples.front().x[0].alpha));
  }
  EXPECT_GT(swing, 1e-3);  // it does move
  EXPECT_EQ(r.stats.switches, 0);
  // Scale: the kinetic energy it starts with.
  EXPECT_LE(worst, tol * std::fabs(e0 - chain_energy(plant,
                                                     [&] {
                                                       auto x = r.samples.front().x;
                                                       for (auto& s : x) s.theta_dot = s.alpha_dot = 0;
                                                       return x;
                                                     }())))
      << "energy drift " << worst;
}

TEST(ChainEnergy, FreeTwoLinkConservesEnergy) {
  expect_conserved(test::frictionless(test::two_link()), 3.0, 1e-7);
}

TEST(ChainEnergy, FreeSixJointConservesEnergy) {
  expect_conserved(test::frictionless(test::six_joint()), 1.0, 1e-7);
}

// The Lagrangian L = T - V with T = 1/2 q'^T M q': tau = d/dt dL/dq' - dL/dq. With q'' = 0:
// tau = (dM/dt) q' - dT/dq + dV/dq, each by central differences of M and V along the motion.
TEST(ChainDynamics, NewtonEulerMatchesTheLagrangian) {
  for (const ChainPlant& plant : {test::two_link(), test::six_joint()}) {
    const int n = plant.size();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.5, 1.5);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(n), qd(n), qdd(n);
      for (int j = 0; j < n; ++j) q[j] = uni(rng), qd[j] = uni(rng), qdd[j] = uni(rng);
      const Eigen::MatrixXd M = mass_matrix(plant, q);
      // M symmetric positive definite, and 1/2 q'^T M q' equals the bodies' kinetic energy.
      EXPECT_LE((M - M.transpose()).norm(), 1e-14 * M.norm());
      EXPECT_GT(M.llt().matrixL().toDenseMatrix().diagonal().minCoeff(), 0.0);
      auto potential = [&](const Eigen::VectorXd& qq) {
        std::vector<PlantState> x(static_cast<std::size_t>(n));
        for (int j = 0; j < n; ++j) x[static_cast<std::size_t>(j)].theta = qq[j];
        return chain_energy(plant, x);  // at rest, undeflected: gravity's potential only
      };
      std::vector<PlantState> moving(static_cast<std::size_t>(n));
      for (int j = 0; j < n; ++j) moving[static_cast<std::size_t>(j)] = {q[j], 0.0, 0.0, qd[j]};
      EXPECT_NEAR(0.5 * qd.dot(M * qd), chain_energy(plant, moving) - potential(q),
                  1e-13 * (1 + qd.dot(M * qd)));

      const double h = 1e-5;
      const Eigen::MatrixXd dM = (mass_matrix(plant, q + h * qd) - mass_matrix(plant, q - h * qd)) / (2 * h);
      Eigen::VectorXd lagrange = dM * qd + M * qdd;
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[i] = h;
        const double dT =
            0.5 * qd.dot((mass_matrix(plant, q + e) - mass_matrix(plant, q - e)) * qd) / (2 * h);
        const double dV = (potential(q + e) - potential(q - e)) / (2 * h);
        lagrange[i] += -dT + dV;
      }
      const Eigen::VectorXd tau = rigid_inverse_dynamics(plant, q, qd, qdd);
      EXPECT_LE((tau - lagrange).norm(), 1e-7 * (1 + tau.norm())) << "trial " << trial << " n " << n;
    }
  }
}

}  // namespace
}  // namespace flatarm::sim
