// The rigid computed-torque feed-forward: for N = 1 against the link equation written out,
// its breakpoints at the sign changes of q', and on a plant with stiff joints it tracks.

#include <gtest/gtest.h>

#include <cmath>

#include "chain_examples.hpp"
#include "flatarm/parameters.hpp"

namespace flatarm::sim {
namespace {

TEST(ChainRigidFeedForward, OneLinkIsTheRigidLinkEquation) {
  const Parameters<double> p = Parameters<double>::table1();
  BoundaryPolynomial<double> q;
  ASSERT_EQ(q.build_rest_to_rest(0.0, 0.5, 0.0, 1.0), Result::Ok);
  for (InputKind kind : {InputKind::Torque, InputKind::Voltage}) {
    const ChainInput in = rigid_feedforward_input(chain_plant(p), {q}, kind);
    for (double t : {0.1, 0.37, 0.5, 0.81}) {
      Jet<double> y{};
      q.evaluate(t, y);
      // (JL + Jh) q'' - m g h sin q + b q' + fc sgn q'  (g < 0: q = 0 hangs down)
      const double tau =
          (p.JL + p.Jh) * y[2] - p.m * p.g * p.h * std::sin(y[0]) + p.b * y[1] + p.fc * (y[1] > 0 ? 1 : -1);
      const double k = p.Kg * p.Km;
      const double expected =
          kind == InputKind::Torque ? tau : p.Rm * tau / (p.eta_g * p.eta_m * k) + k * y[1];
      double u = 0;
      in.value(t, &u);
      EXPECT_NEAR(u, expected, 1e-12 * (1 + std::fabs(expected))) << "t = " << t;
    }
  }
}

TEST(ChainRigidFeedForward, BreakpointsAtVelocitySignChanges) {
  // A general boundary move that overshoots: q' changes sign once inside (t1, t2).
  BoundaryPolynomial<double> q;
  BoundaryJet<double, 4> from{}, to{};
  from[1] = 2.0;  // leaves forward, arrives at rest behind: q' reverses
  to[0] = -0.2;
  ASSERT_EQ(q.build(from, to, 0.0, 1.0), Result::Ok);
  const ChainInput in = rigid_feedforward_input(test::two_link(), {q, q});
  std::vector<double> inside;
  for (double b : in.breakpoints)
    if (b > 0 && b < 1) inside.push_back(b);
  ASSERT_GE(inside.size(), 1u);
  for (double b : inside) {
    Jet<double> before{}, after{};
    q.evaluate(std::nextafter(b, 0.0), before);
    q.evaluate(b, after);
    EXPECT_LE(before[1] * after[1], 0.0) << b;
  }
}

TEST(ChainRigidFeedForward, TracksOnAStiffPlant) {
  // As the joints stiffen the elastic plant tends to the rigid chain: the error shrinks with Ks.
  BoundaryPolynomial<double> q0, q1;
  ASSERT_EQ(q0.build_rest_to_rest(-M_PI / 2, -M_PI / 2 + 0.8, 0.0, 1.0), Result::Ok);
  ASSERT_EQ(q1.build_rest_to_rest(0.0, -0.6, 0.0, 1.0), Result::Ok);
  double last = 1e300;
  for (double scale : {1.0, 100.0}) {
    ChainPlant plant = test::two_link();
    for (auto& d : plant.drives) d.Ks *= scale, d.fc = 0;
    const ChainInput in = rigid_feedforward_input(plant, {q0, q1}, InputKind::Torque);
    // Start on the rigid solution: deflection alpha = -tau_L/Ks of the static arm.
    const Eigen::VectorXd tau = rigid_inverse_dynamics(plant, Eigen::Vector2d(-M_PI / 2, 0.0),
                                                       Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    std::vector<PlantState> x0(2);
    const double qs[2] = {-M_PI / 2, 0.0};
    for (int j = 0; j < 2; ++j) {
      const double a = -tau[j] / plant.drives[static_cast<std::size_t>(j)].Ks;
      x0[static_cast<std::size_t>(j)] = {qs[j] - a, 0, a, 0};
    }
    Options o;
    o.output_times = sample_times(0, 1.5, 1000);
    const ChainSimulation r = simulate_chain(plant, in, x0, 0, 1.5, o);
    ASSERT_TRUE(r.ok()) << r.error->message;
    double worst = 0;
    for (const ChainSample& s : r.samples) {
      Jet<double> y0{}, y1{};
      q0.evaluate(s.t, y0);
      q1.evaluate(s.t, y1);
      worst = std::fmax(worst, std::fabs(s.x[0].theta + s.x[0].alpha - y0[0]));
      worst = std::fmax(worst, std::fabs(s.x[1].theta + s.x[1].alpha - y1[0]));
    }
    // The rigid model's error is O(1/Ks): a hundred times stiffer, some fifty times better at least.
    EXPECT_LT(worst, 0.02 * last) << "Ks x " << scale;
    last = worst;
  }
}

}  // namespace
}  // namespace flatarm::sim
