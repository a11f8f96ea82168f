#pragma once
// The rigid chain's Newton-Euler recursion in double with preallocated workspace, for the
// chain plant's right-hand side (internal to flatarm::sim).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "flatarm/sim/chain.hpp"

namespace flatarm::sim::detail {

class ChainDynamics {
 public:
  explicit ChainDynamics(const ChainPlant& plant);

  int size() const noexcept { return n_; }
  /// Frames, axes and centres of mass at q (root frame); every other call uses the last q.
  void kinematics(const double* q);
  /// tau = M q'' + c + (g if gravity): one forward and one backward pass.
  void newton_euler(const double* q_dot, const double* q_ddot, bool gravity, double* tau);
  /// M(q) at the last kinematics(): column i is the pass with q'' = e_i, no rate, no gravity.
  const Eigen::MatrixXd& mass_matrix();
  /// q'' = M^-1 (-c - g - rhs_torque) at the last kinematics(); false if M is not positive definite.
  bool link_accelerations(const double* q_dot, const double* spring_torque, double* q_ddot);
  /// Kinetic energy of the links from their body velocities.
  double kinetic_energy(const double* q_dot);
  /// Gravity's potential -sum m_i g . c_i.
  double potential_energy() const;

 private:
  const ChainPlant& plant_;
  int n_;
  std::vector<Eigen::Matrix3d> R_, Iw_;     // link frame, inertia about the COM (root axes)
  std::vector<Eigen::Vector3d> o_, z_, c_;  // joint origin, axis, centre of mass (root frame)
  std::vector<Eigen::Vector3d> F_, Nm_;     // force and moment about the COM, per link
  Eigen::MatrixXd M_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd zero_, unit_, col_, bias_;
};

}  // namespace flatarm::sim::detail
