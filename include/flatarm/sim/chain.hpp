#pragma once
/// @file chain.hpp
/// Reference simulation of the N-joint elastic chain with CVODE (the reduced elastic-joint model
/// of Spong): per joint the motor angle theta (after the gear), its rate, the deflection
/// alpha = q - theta and its rate; the links' rigid-body dynamics by Newton-Euler in double
/// (independent of the core's Taylor recursion, so that the two check each other), gravity,
/// viscous and stick-slip Coulomb friction at every motor independently, voltage or torque
/// input per joint. Not real-time (allocates, uses std::function).
///
///   links:  M(q) q'' + c(q, q') + g(q) + K alpha = 0
///   motors: Jh theta'' - K alpha = tau - b theta' - F_c     (per joint)
///
/// The link equation does not involve the motors' friction modes: a stuck motor only fixes its
/// theta, so q'' = M^-1 (-c - g - K alpha) in every mode.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "flatarm/chain/description.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/sim/input.hpp"
#include "flatarm/sim/options.hpp"
#include "flatarm/sim/simulate.hpp"
#include "flatarm/sim/state.hpp"

namespace flatarm::sim {

/// The chain as the plant integrates it: the description's data with N known at run time.
/// Its parameters may differ from the planner's (a mismatched plant).
struct ChainPlant {
  std::vector<chain::JointFrame<double>> joints;
  std::vector<chain::LinkInertia<double>> links;
  std::vector<chain::JointDrive<double>> drives;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in the root frame [m/s^2]
  int size() const noexcept { return static_cast<int>(joints.size()); }
};

template <int N>
ChainPlant chain_plant(const chain::ChainDescription<double, N>& d) {
  ChainPlant p;
  p.joints.assign(d.joints.begin(), d.joints.end());
  p.links.assign(d.links.begin(), d.links.end());
  p.drives.assign(d.drives.begin(), d.drives.end());
  p.gravity = d.gravity;
  return p;
}

/// The single link of the paper as a one-joint chain: axis y, centre of mass at distance h on
/// the link's -z axis, so that the gravity torque is m g h sin(q) as in the single-link plant
/// (g = -9.81 there: q = 0 hangs down), JL about the joint axis.
ChainPlant chain_plant(const Parameters<double>& p);

/// Empty when the plant is usable, else what is wrong (naming the joint and the field).
std::string check_chain_plant(const ChainPlant& plant);

/// The rigid chain's inverse dynamics tau_L = M(q) q'' + c(q, q') + g(q) [N m] by one
/// Newton-Euler pass (in the root frame, double).
Eigen::VectorXd rigid_inverse_dynamics(const ChainPlant& plant, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& q_dot, const Eigen::VectorXd& q_ddot);
/// M(q) by N Newton-Euler passes (zero rate and gravity, unit accelerations).
Eigen::MatrixXd mass_matrix(const ChainPlant& plant, const Eigen::VectorXd& q);
/// Kinetic energy of links (from each body's velocity, not from M) and motors, spring energy
/// and gravity's potential [J]: conserved with zero torque input and b = fc = 0.
double chain_energy(const ChainPlant& plant, const std::vector<PlantState>& x);

/// What drives the chain: per joint a voltage or a motor-side torque, one function writing all
/// N values at t, and the times where any of them may jump.
struct ChainInput {
  std::vector<InputKind> kinds;                ///< one per joint
  std::function<void(double, double*)> value;  ///< writes N values (V or N m) at t
  std::vector<double> breakpoints;             ///< any order, duplicates allowed
};

/// Constant input on every joint (zero torque: the free chain).
ChainInput constant_chain_input(InputKind kind, std::vector<double> values);

/// The rigid-model feed-forward: computed torque for the same chain with stiff joints
/// (theta = q) on the given per-joint polynomials, tau = tau_L(q, q', q'') + Jh q'' + b q' +
/// fc sgn(q'), as voltage (V = Rm tau/(eta_g eta_m Kg Km) + Kg Km q') or torque. Breakpoints:
/// t1, t2 and where some q' changes sign inside the move. The model and polynomials are copied.
ChainInput rigid_feedforward_input(const ChainPlant& model, const std::vector<BoundaryPolynomial<double>>& q,
                                   InputKind kind = InputKind::Voltage);

/// The chain at one output time.
struct ChainSample {
  double t{};
  std::vector<PlantState> x;       ///< per joint; the link angle is theta + alpha
  std::vector<double> input;       ///< the input's values at t
  std::vector<FrictionMode> mode;  ///< per motor
};

struct ChainStats {
  long steps{};             ///< CVODE steps, all pieces
  long rhs_evals{};         ///< right-hand side evaluations
  long pieces{};            ///< CVODE (re)starts
  int switches{};           ///< friction mode changes, all motors
  std::vector<int> sticks;  ///< per motor: times it stuck
  std::vector<int> slips;   ///< per motor: times it started slipping (or reversed)
  double seconds{};         ///< wall-clock time of simulate_chain()
};

struct ChainSimulation {
  std::vector<ChainSample> samples;  ///< at the output times, up to a failure
  ChainStats stats;
  std::optional<SimError> error{};
  bool ok() const noexcept { return !error.has_value(); }
};

/// Integrates the chain from x0 (one state per joint) at t0 to t_end, with the single-link
/// plant's rules at each motor: pieces between the input's breakpoints; a motor at rest sticks
/// while its net torque tau + Ks alpha stays in [-fc, fc] (a CVODE root when it leaves), a
/// slipping motor stops at the root theta' = 0 and is decided afresh; any subset of motors may
/// be stuck. Options as for simulate(). Never throws for bad input; returns an error instead.
ChainSimulation simulate_chain(const ChainPlant& plant, const ChainInput& input,
                               const std::vector<PlantState>& x0, double t0, double t_end,
                               const Options& options = {});

}  // namespace flatarm::sim
