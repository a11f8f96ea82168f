#pragma once
/// @file chain/model.hpp
/// The elastic chain as an arm model (feedforward.hpp): N revolute joints with elastic
/// transmissions, the reduced model of Spong (De Luca and Book, "Robots with flexible
/// elements", Springer Handbook of Robotics):
///   links:  M(q) q'' + c(q, q') + g(q) + K alpha = 0,  i.e.  K alpha = -tau_L(q, q', q'')
///   motors: Jh theta'' - K alpha = tau - b theta' - fc sgn(theta')   (per joint)
///   amplifier: V = Rm i + Kg Km theta',  tau = eta_g eta_m Kg Km i
/// with alpha = q - theta and tau_L the rigid chain's inverse dynamics. The flat output is q:
/// theta = q + K^-1 tau_L needs tau_L', tau_L'', hence q up to q''''. For N = 1 the link
/// equation is the single link's JL y'' + Ks alpha - m g h sin y = 0 (inverse.hpp).
///
/// tau_L and its two time derivatives come from one recursive Newton-Euler pass in truncated
/// Taylor arithmetic (taylor.hpp): q, q', q'' enter as series of order 2, so every velocity,
/// acceleration, force and moment of the recursion carries two derivatives along. O(N).
///
/// Frames: the recursion runs in frames whose z axis is the joint axis. For joint j the
/// constant rotation A_j takes z to the URDF axis; the "internal" frame of the link moved by
/// joint j is its URDF frame rotated by A_j. Then the transform from link j-1 to link j is
/// C_j Rz(q_j) with C_j = A_{j-1}^T origin_R_j A_j constant (A_{-1} = I: the root frame), and
/// a rotation by q_j costs four products instead of Rodrigues' formula.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <array>
#include <cmath>
#include <cstdint>

#include "flatarm/chain/description.hpp"
#include "flatarm/chain/taylor.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/status.hpp"
#include "flatarm/trajectory.hpp"

namespace flatarm::chain {

/// States and inputs of every joint at one instant, and the rigid load torque.
template <class Scalar, int N>
struct ChainState {
  std::array<MotionState<Scalar>, N> joints{};  ///< theta, alpha (= q - theta), their rates, torque, i, V
  std::array<std::array<Scalar, 3>, N> load{};  ///< tau_L, tau_L', tau_L'' per joint [N m, N m/s, N m/s^2]
};

/// Checks what the inverse divides by or relies on: finite frames, a non-zero axis, mass >= 0,
/// finite inertia, finite gravity, and each drive key by the single link's rules.
template <class Scalar, int N>
Status validate(const ChainDescription<Scalar, N>& d) noexcept {
  // Status::joint names the joint at fault, Status::field a drive or amplifier key.
  auto bad = [](int j, Result r) { return Status{r, Field::none, -1, j}; };
  for (int j = 0; j < N; ++j) {
    const JointFrame<Scalar>& f = d.joints[j];
    if (!f.origin_R.allFinite() || !f.origin_p.allFinite()) return bad(j, Result::JointOriginNotFinite);
    if (!f.axis.allFinite() || !(f.axis.norm() > Scalar(0))) return bad(j, Result::JointAxisInvalid);
    const LinkInertia<Scalar>& l = d.links[j];
    if (!std::isfinite(l.mass) || l.mass < Scalar(0)) return bad(j, Result::LinkMassInvalid);
    if (!l.com.allFinite()) return bad(j, Result::LinkComNotFinite);
    if (!l.inertia.allFinite()) return bad(j, Result::LinkInertiaNotFinite);
    JointDrive<Scalar> drive = d.drives[j];
    JointAmplifier<Scalar> amp = d.amplifiers[j];
    for (const Field field : kDriveFields) {
      const Result e =
          check_value(kFields[static_cast<std::size_t>(field)].rule, *drive_field(drive, amp, field));
      if (e != Result::Ok) return Status{e, field, -1, j};
    }
  }
  if (!d.gravity.allFinite()) return bad(-1, Result::GravityNotFinite);
  return {};
}

/// The precomputed chain: constant frames and inertias in the internal frames, drive
/// constants per joint. The arm-model concept of feedforward.hpp with N motors.
template <class ScalarT, int N>
struct ChainModel {
  static_assert(N >= 1, "a chain has at least one joint");
  static_assert(N <= Status::kMaxJoint + 1, "more joints than Status can name");
  using Scalar = ScalarT;
  using Flat = JointJets<Scalar, N>;
  using State = ChainState<Scalar, N>;
  static constexpr int kMotors = N;
  using V3 = Vec3<Scalar>;
  using M3 = Mat3<Scalar>;

  std::array<M3, N> C{};         ///< internal frame of link j-1 -> joint j's frame at q_j = 0
  std::array<V3, N> p{};         ///< joint j's origin in link j-1's internal frame [m]
  std::array<Scalar, N> mass{};  ///< [kg]
  std::array<V3, N> h{};         ///< first moment m c in the internal frame [kg m]
  std::array<M3, N> I{};         ///< inertia about the frame origin, internal axes [kg m^2]
  V3 gravity{V3::Zero()};        ///< in the root frame [m/s^2]
  std::array<Scalar, N> Ks{}, inv_Ks{}, Jh{}, b{}, fc{};
  std::array<Scalar, N> k_emf{};         ///< Kg Km [V s/rad]
  std::array<Scalar, N> amps_per_nm{};   ///< 1/(eta_g eta_m Kg Km)
  std::array<Scalar, N> volts_per_nm{};  ///< Rm/(eta_g eta_m Kg Km)

  /// Precomputes from a validated description (see validate()).
  static ChainModel from(const ChainDescription<Scalar, N>& d) noexcept {
    ChainModel md{};
    M3 A_prev = M3::Identity();
    for (int j = 0; j < N; ++j) {
      const M3 A = align_z(d.joints[j].axis);
      md.C[j] = A_prev.transpose() * d.joints[j].origin_R * A;
      md.p[j] = A_prev.transpose() * d.joints[j].origin_p;
      const LinkInertia<Scalar>& l = d.links[j];
      const V3 c = A.transpose() * l.com;
      md.mass[j] = l.mass;
      md.h[j] = l.mass * c;
      // Parallel axes: I_o = I_c + m (|c|^2 1 - c c^T).
      md.I[j] =
          A.transpose() * l.inertia * A + l.mass * (c.squaredNorm() * M3::Identity() - c * c.transpose());
      A_prev = A;
      const JointDrive<Scalar>& dr = d.drives[j];
      md.Ks[j] = dr.Ks;
      md.inv_Ks[j] = Scalar(1) / dr.Ks;
      md.Jh[j] = dr.Jh;
      md.b[j] = dr.b;
      md.fc[j] = dr.fc;
      md.k_emf[j] = dr.Kg * dr.Km;
      md.amps_per_nm[j] = Scalar(1) / (dr.eta_g * dr.eta_m * dr.Kg * dr.Km);
      md.volts_per_nm[j] = dr.Rm * md.amps_per_nm[j];
    }
    md.gravity = d.gravity;
    return md;
  }

  /// A rotation A with A e_z = axis/|axis| (columns x, y, z of the internal frame). Exactly the
  /// identity for the z axis.
  static M3 align_z(const V3& axis) noexcept {
    const V3 z = axis.normalized();
    // The coordinate axis least aligned with z gives a well-conditioned x.
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::fabs(z[i]) < std::fabs(z[k])) k = i;
    V3 x = V3::Unit(k) - z[k] * z;
    x.normalize();
    M3 A;
    A.col(0) = x;
    A.col(1) = z.cross(x);
    A.col(2) = z;
    return A;
  }

  /// Rigid inverse dynamics in Taylor arithmetic of order D: q, qd, qdd are the series of q,
  /// q', q'' per joint (qd's coefficients are q's shifted, but they are independent inputs so
  /// that D = 0 is the plain Newton-Euler tau_L(q, q', q'')). Writes tau_L's series.
  /// @see Luh, Walker and Paul (1980) for the recursion; taylor.hpp for the arithmetic.
  template <int D>
  void load_series(const std::array<taylor::Series<Scalar, D>, N>& q,
                   const std::array<taylor::Series<Scalar, D>, N>& qd,
                   const std::array<taylor::Series<Scalar, D>, N>& qdd,
                   std::array<taylor::Series<Scalar, D>, N>& tau) const noexcept {
    using namespace taylor;
    using VS = VecSeries<Scalar, D>;
    std::array<Series<Scalar, D>, N> s{}, c{};
    std::array<VS, N> f{}, n{};
    // Base: at rest, accelerating by -g (gravity as a fictitious acceleration of the root).
    VS w{}, dw{}, a{};
    for (int k = 0; k <= D; ++k) w[k] = dw[k] = a[k] = V3::Zero();
    a[0] = -gravity;
    for (int j = 0; j < N; ++j) {
      sincos<Scalar, D>(q[j], s[j], c[j]);
      // Origin acceleration of link j in link j-1's frame, then both frames' rotations.
      VS a_origin = a;
      if (j > 0) {
        // cppcheck-suppress containerOutOfBounds ; j < N here (a false positive for N = 1)
        add_to<Scalar, D>(a_origin, cross<Scalar, D>(dw, p[j]));
        // cppcheck-suppress containerOutOfBounds
        add_to<Scalar, D>(a_origin, cross<Scalar, D>(w, cross<Scalar, D>(w, p[j])));
      }
      a = rotate_z_transpose<Scalar, D>(s[j], c[j], apply_transpose<Scalar, D>(C[j], a_origin));
      const VS w_in = rotate_z_transpose<Scalar, D>(s[j], c[j], apply_transpose<Scalar, D>(C[j], w));
      const VS dw_in = rotate_z_transpose<Scalar, D>(s[j], c[j], apply_transpose<Scalar, D>(C[j], dw));
      // w_j = w_in + z q', dw_j = dw_in + z q'' + w_in x z q'.
      w = w_in;
      dw = dw_in;
      Series<Scalar, D> wx_qd{}, wy_qd{};
      cauchy<D>(w_in, qd[j], wx_qd, [](const V3& v, Scalar x) { return v.x() * x; });
      cauchy<D>(w_in, qd[j], wy_qd, [](const V3& v, Scalar x) { return v.y() * x; });
      for (int k = 0; k <= D; ++k) {
        w[k].z() += qd[j][k];
        dw[k] += V3(wy_qd[k], -wx_qd[k], qdd[j][k]);
      }
      // Newton and Euler about the frame origin: F = m a + dw x h + w x (w x h),
      // N = I dw + w x (I w) + h x a.
      f[j] = cross<Scalar, D>(dw, h[j]);
      add_to<Scalar, D>(f[j], cross<Scalar, D>(w, cross<Scalar, D>(w, h[j])));
      for (int k = 0; k <= D; ++k) f[j][k] += mass[j] * a[k];
      n[j] = apply<Scalar, D>(I[j], dw);
      add_to<Scalar, D>(n[j], cross<Scalar, D>(w, apply<Scalar, D>(I[j], w)));
      add_to<Scalar, D>(n[j], cross<Scalar, D>(h[j], a));
    }
    // Backward: each link passes its force and moment to its parent.
    for (int j = N - 1; j >= 0; --j) {
      for (int k = 0; k <= D; ++k) tau[j][k] = n[j][k].z();
      if (j == 0) break;
      const VS fp = apply<Scalar, D>(C[j], rotate_z<Scalar, D>(s[j], c[j], f[j]));
      const VS np = apply<Scalar, D>(C[j], rotate_z<Scalar, D>(s[j], c[j], n[j]));
      add_to<Scalar, D>(f[j - 1], fp);
      add_to<Scalar, D>(n[j - 1], np);
      add_to<Scalar, D>(n[j - 1], cross<Scalar, D>(p[j], fp));
    }
  }

  /// The rigid chain's inverse dynamics tau_L(q, q', q'') (plain Newton-Euler).
  void rigid_torque(const std::array<Scalar, N>& q, const std::array<Scalar, N>& qd,
                    const std::array<Scalar, N>& qdd, std::array<Scalar, N>& tau) const noexcept {
    std::array<taylor::Series<Scalar, 0>, N> sq{}, sqd{}, sqdd{}, st{};
    for (int j = 0; j < N; ++j) {
      sq[j][0] = q[j];
      sqd[j][0] = qd[j];
      sqdd[j][0] = qdd[j];
    }
    load_series<0>(sq, sqd, sqdd, st);
    for (int j = 0; j < N; ++j) tau[j] = st[j][0];
  }

  /// tau_L, tau_L', tau_L'' per joint from the jets of q (needs q up to q'''').
  void load_torque(const Flat& y, std::array<std::array<Scalar, 3>, N>& out) const noexcept {
    std::array<taylor::Series<Scalar, 2>, N> q{}, qd{}, qdd{}, tau{};
    for (int j = 0; j < N; ++j) {
      // Series coefficients x^(k)/k!: q'' / 2 etc.
      q[j] = {y[j][0], y[j][1], Scalar(0.5) * y[j][2]};
      qd[j] = {y[j][1], y[j][2], Scalar(0.5) * y[j][3]};
      qdd[j] = {y[j][2], y[j][3], Scalar(0.5) * y[j][4]};
    }
    load_series<2>(q, qd, qdd, tau);
    for (int j = 0; j < N; ++j) out[j] = {tau[j][0], tau[j][1], Scalar(2) * tau[j][2]};
  }

  /// States and inputs from the jets of q: alpha = -tau_L/Ks (and its derivatives),
  /// theta = q - alpha, then each motor equation for tau and the amplifier for i and V.
  void inverse(const Flat& y, State& x) const noexcept {
    load_torque(y, x.load);
    for (int j = 0; j < N; ++j) {
      MotionState<Scalar>& m = x.joints[j];
      const std::array<Scalar, 3>& tl = x.load[j];
      m.alpha = -tl[0] * inv_Ks[j];
      m.alpha_dot = -tl[1] * inv_Ks[j];
      m.alpha_ddot = -tl[2] * inv_Ks[j];
      m.theta = y[j][0] - m.alpha;
      m.theta_dot = y[j][1] - m.alpha_dot;
      m.theta_ddot = y[j][2] - m.alpha_ddot;
      // Ks alpha = -tau_L: the spring torque the motor side feels.
      const Scalar spring = -tl[0];
      const Scalar coulomb = m.theta_dot > Scalar(0) ? fc[j] : (m.theta_dot < Scalar(0) ? -fc[j] : Scalar(0));
      m.torque = (Jh[j] * m.theta_ddot + (b[j] * m.theta_dot - spring)) + coulomb;
      m.current = m.torque * amps_per_nm[j];
      m.voltage = volts_per_nm[j] * m.torque + k_emf[j] * m.theta_dot;
    }
  }

  /// theta'_j, whose sign switches motor j's Coulomb term.
  static Scalar motor_rate(const State& x, int j) noexcept { return x.joints[j].theta_dot; }
};

}  // namespace flatarm::chain
