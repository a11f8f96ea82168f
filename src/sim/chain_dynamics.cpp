#include "chain_dynamics.hpp"

#include <cmath>

namespace flatarm::sim::detail {

namespace {

/// Rotation by angle about the unit axis a (Rodrigues).
Eigen::Matrix3d rotation(const Eigen::Vector3d& a, double angle) {
  Eigen::Matrix3d k;
  k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * k + (1 - std::cos(angle)) * (k * k);
}

}  // namespace

ChainDynamics::ChainDynamics(const ChainPlant& plant)
    : plant_(plant),
      n_(plant.size()),
      R_(static_cast<std::size_t>(n_)),
      Iw_(static_cast<std::size_t>(n_)),
      o_(static_cast<std::size_t>(n_)),
      z_(static_cast<std::size_t>(n_)),
      c_(static_cast<std::size_t>(n_)),
      F_(static_cast<std::size_t>(n_)),
      Nm_(static_cast<std::size_t>(n_)),
      M_(n_, n_),
      llt_(n_),
      zero_(Eigen::VectorXd::Zero(n_)),
      unit_(Eigen::VectorXd::Zero(n_)),
      col_(n_),
      bias_(n_) {}

void ChainDynamics::kinematics(const double* q) {
  Eigen::Matrix3d Rp = Eigen::Matrix3d::Identity();
  Eigen::Vector3d op = Eigen::Vector3d::Zero();
  for (int j = 0; j < n_; ++j) {
    const auto& f = plant_.joints[static_cast<std::size_t>(j)];
    const auto& l = plant_.links[static_cast<std::size_t>(j)];
    const auto u = static_cast<std::size_t>(j);
    const Eigen::Matrix3d Rj = Rp * f.origin_R;
    o_[u] = op + Rp * f.origin_p;
    z_[u] = Rj * f.axis;
    R_[u] = Rj * rotation(f.axis, q[j]);
    c_[u] = o_[u] + R_[u] * l.com;
    Iw_[u] = R_[u] * l.inertia * R_[u].transpose();
    Rp = R_[u];
    op = o_[u];
  }
}

void ChainDynamics::newton_euler(const double* q_dot, const double* q_ddot, bool gravity, double* tau) {
  // Forward: angular rate and acceleration of each link, acceleration of its origin and COM.
  // Gravity enters as an upward acceleration of the root (the usual Newton-Euler device).
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = gravity ? Eigen::Vector3d(-plant_.gravity) : Eigen::Vector3d::Zero();
  Eigen::Vector3d op = Eigen::Vector3d::Zero();
  for (int j = 0; j < n_; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const Eigen::Vector3d r = o_[u] - op;
    a += wd.cross(r) + w.cross(w.cross(r));
    const Eigen::Vector3d zq = z_[u] * q_dot[j];
    wd += z_[u] * q_ddot[j] + w.cross(zq);
    w += zq;
    const Eigen::Vector3d rc = c_[u] - o_[u];
    const Eigen::Vector3d ac = a + wd.cross(rc) + w.cross(w.cross(rc));
    const double m = plant_.links[u].mass;
    F_[u] = m * ac;
    Nm_[u] = Iw_[u] * wd + w.cross(Iw_[u] * w);
    op = o_[u];
  }
  // Backward: force and moment (about the joint origin) transmitted through each joint.
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (int j = n_ - 1; j >= 0; --j) {
    const auto u = static_cast<std::size_t>(j);
    if (j + 1 < n_) n += (o_[u + 1] - o_[u]).cross(f);  // the child's force acts at its origin
    n += Nm_[u] + (c_[u] - o_[u]).cross(F_[u]);
    f += F_[u];
    tau[j] = z_[u].dot(n);
  }
}

const Eigen::MatrixXd& ChainDynamics::mass_matrix() {
  for (int i = 0; i < n_; ++i) {
    unit_.setZero();
    unit_[i] = 1;
    newton_euler(zero_.data(), unit_.data(), false, col_.data());
    M_.col(i) = col_;
  }
  // Symmetric up to round-off: mirror the lower triangle (the one the Cholesky factor reads).
  M_.triangularView<Eigen::StrictlyUpper>() = M_.transpose();
  return M_;
}

bool ChainDynamics::link_accelerations(const double* q_dot, const double* spring_torque, double* q_ddot) {
  mass_matrix();
  newton_euler(q_dot, zero_.data(), true, bias_.data());
  for (int j = 0; j < n_; ++j) bias_[j] = -bias_[j] - spring_torque[j];
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success) return false;
  Eigen::Map<Eigen::VectorXd>(q_ddot, n_) = llt_.solve(bias_);
  return true;
}

double ChainDynamics::kinetic_energy(const double* q_dot) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), op = Eigen::Vector3d::Zero();
  double T = 0;
  for (int j = 0; j < n_; ++j) {
    const auto u = static_cast<std::size_t>(j);
    v += w.cross(o_[u] - op);
    w += z_[u] * q_dot[j];
    const Eigen::Vector3d vc = v + w.cross(c_[u] - o_[u]);
    T += 0.5 * plant_.links[u].mass * vc.squaredNorm() + 0.5 * w.dot(Iw_[u] * w);
    op = o_[u];
  }
  return T;
}

double ChainDynamics::potential_energy() const {
  double V = 0;
  for (int j = 0; j < n_; ++j)
    V -= plant_.links[static_cast<std::size_t>(j)].mass * plant_.gravity.dot(c_[static_cast<std::size_t>(j)]);
  return V;
}

}  // namespace flatarm::sim::detail
