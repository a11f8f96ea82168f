#include "link_mode.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace flatarm::compare {

Mode clamped_link_mode(const Parameters<double>& p, double y_target) {
  const double mgh = p.m * p.g * p.h;
  const double w2 = (p.Ks - mgh * std::cos(y_target)) / p.JL;
  const double w = std::sqrt(w2);
  return {w, w / (2.0 * M_PI), 0.0};
}

Mode slipping_link_mode(const Parameters<double>& p, double y_target) {
  return closed_loop_link_mode(p, y_target, 0.0, 0.0);
}

Mode closed_loop_link_mode(const Parameters<double>& p, double y_target, double kp, double kd) {
  // [JL+Jh JL; JL JL] [theta''; alpha''] = [-B theta' + G (theta + alpha); -Ks alpha + G (theta + alpha)]
  // with B = b + eta (Kg Km)^2 / Rm and G = mgh cos y_target (deviations about the target);
  // the PD adds -(eta Kg Km/Rm)(kp theta + kd theta') to the motor torque.
  const double kt = p.Kg * p.Km;
  const double B = p.b + p.eta_g * p.eta_m * kt * kt / p.Rm;
  const double G = p.m * p.g * p.h * std::cos(y_target);
  const double gain = p.eta_g * p.eta_m * kt / p.Rm;
  Eigen::Matrix2d M;
  M << p.JL + p.Jh, p.JL, p.JL, p.JL;
  Eigen::Matrix2d Kq;  // coefficients of (theta, alpha) on the right-hand side
  Kq << G - gain * kp, G, G, -p.Ks + G;
  Eigen::Matrix2d Dq;  // coefficients of (theta', alpha')
  Dq << -B - gain * kd, 0.0, 0.0, 0.0;
  const Eigen::Matrix2d Mi = M.inverse();
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity();
  A.block<2, 2>(2, 0) = Mi * Kq;
  A.block<2, 2>(2, 2) = Mi * Dq;
  const Eigen::EigenSolver<Eigen::Matrix4d> es(A);
  Mode best{0.0, 0.0, 1.0};
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    if (l.imag() <= 0.0) continue;  // one of each conjugate pair
    const double w = std::abs(l);
    best = {w, w / (2.0 * M_PI), -l.real() / w};
  }
  return best;
}

}  // namespace flatarm::compare
