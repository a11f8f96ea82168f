#pragma once
/// @file chain/description.hpp
/// An N-joint serial chain of revolute joints with elastic transmissions: the geometry and
/// inertia of the links (as a URDF gives them, fixed joints already merged) and each joint's
/// elastic and motor constants. Immutable parameters only: the chain's feed-forward (its
/// inverse by Newton-Euler in Taylor arithmetic) and the reference plant both read this.
///
/// Conventions (URDF): link 0 is the root (fixed, the world); joint j (0-based) connects link j
/// to link j + 1. Its frame is the parent link's frame moved by (origin_R, origin_p) and then
/// rotated by q_j about `axis` (a unit vector in the joint frame). Link j + 1's frame is
/// joint j's frame after that rotation. Gravity is given in the root frame. Deflection
/// alpha = q - theta (link angle minus motor angle after the gear), as in the single link.

#include <Eigen/Core>
#include <array>

#include "flatarm/parameters.hpp"

namespace flatarm::chain {

template <class Scalar>
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;

/// Where joint j sits on its parent link and about which axis it turns.
template <class Scalar>
struct JointFrame {
  Mat3<Scalar> origin_R{Mat3<Scalar>::Identity()};  ///< parent link frame -> joint frame (at q = 0)
  Vec3<Scalar> origin_p{Vec3<Scalar>::Zero()};      ///< joint origin in the parent link frame [m]
  Vec3<Scalar> axis{Vec3<Scalar>::UnitZ()};         ///< unit rotation axis in the joint frame
};

/// The rigid body moved by joint j (link j + 1 with every link fixed to it merged in).
template <class Scalar>
struct LinkInertia {
  Scalar mass{0};                              ///< [kg]
  Vec3<Scalar> com{Vec3<Scalar>::Zero()};      ///< centre of mass in the link frame [m]
  Mat3<Scalar> inertia{Mat3<Scalar>::Zero()};  ///< about the centre of mass, link-frame axes [kg m^2]
};

/// The elastic transmission and motor of one joint (the single link's drive constants).
template <class Scalar>
struct JointDrive {
  Scalar Ks{Scalar(1.61)};     ///< joint stiffness [N m/rad]
  Scalar Jh{Scalar(0.0021)};   ///< hub (motor side, after the gear) inertia [kg m^2]
  Scalar b{Scalar(0.175)};     ///< viscous friction at the motor [N m s/rad]
  Scalar fc{Scalar(1.734)};    ///< Coulomb friction at the motor [N m]
  Scalar Km{Scalar(0.00767)};  ///< motor constant [N m/A = V s/rad]
  Scalar Kg{Scalar(70)};       ///< gear ratio [-]
  Scalar Rm{Scalar(2.6)};      ///< armature resistance [ohm]
  Scalar eta_g{Scalar(1)};     ///< gearbox efficiency (0, 1]
  Scalar eta_m{Scalar(1)};     ///< motor efficiency (0, 1]
};

/// The amplifier of one joint (limits, not physics).
template <class Scalar>
struct JointAmplifier {
  Scalar vmax{Scalar(15)};  ///< voltage limit [V]
  Scalar imax{Scalar(3)};   ///< current limit [A]
};

/// The whole chain, N joints (N <= 7 for the real-time core).
template <class Scalar, int N>
struct ChainDescription {
  static_assert(N >= 1, "a chain has at least one joint");
  std::array<JointFrame<Scalar>, N> joints{};
  std::array<LinkInertia<Scalar>, N> links{};
  std::array<JointDrive<Scalar>, N> drives{};
  std::array<JointAmplifier<Scalar>, N> amplifiers{};
  Vec3<Scalar> gravity{Scalar(0), Scalar(0), Scalar(-9.81)};  ///< in the root frame [m/s^2]
};

/// The same chain in another scalar type (e.g. the double description of a URDF for a float
/// generator).
template <class To, class From, int N>
ChainDescription<To, N> cast(const ChainDescription<From, N>& d) noexcept {
  ChainDescription<To, N> out{};
  for (int j = 0; j < N; ++j) {
    out.joints[j].origin_R = d.joints[j].origin_R.template cast<To>();
    out.joints[j].origin_p = d.joints[j].origin_p.template cast<To>();
    out.joints[j].axis = d.joints[j].axis.template cast<To>();
    out.links[j].mass = To(d.links[j].mass);
    out.links[j].com = d.links[j].com.template cast<To>();
    out.links[j].inertia = d.links[j].inertia.template cast<To>();
    const JointDrive<From>& a = d.drives[j];
    out.drives[j] = {To(a.Ks), To(a.Jh), To(a.b),     To(a.fc),   To(a.Km),
                     To(a.Kg), To(a.Rm), To(a.eta_g), To(a.eta_m)};
    out.amplifiers[j] = {To(d.amplifiers[j].vmax), To(d.amplifiers[j].imax)};
  }
  out.gravity = d.gravity.template cast<To>();
  return out;
}

/// The single-link arm of the paper as a one-joint chain: axis z, the centre of mass at
/// (h, 0, 0) and gravity (-g, 0, 0), so that tau_L = JL q'' - m g h sin q as in the link
/// equation (q = 0 hangs down with the paper's g < 0). The inertia about the centre of mass is
/// JL - m h^2 (JL is about the axis); it must not be negative.
template <class Scalar>
ChainDescription<Scalar, 1> single_link(const Parameters<Scalar>& p,
                                        const Amplifier<Scalar>& a = {}) noexcept {
  ChainDescription<Scalar, 1> d{};
  d.links[0].mass = p.m;
  d.links[0].com = Vec3<Scalar>(p.h, Scalar(0), Scalar(0));
  d.links[0].inertia = Mat3<Scalar>::Identity() * (p.JL - p.m * p.h * p.h);
  d.drives[0] = {p.Ks, p.Jh, p.b, p.fc, p.Km, p.Kg, p.Rm, p.eta_g, p.eta_m};
  d.amplifiers[0] = {a.vmax, a.imax};
  d.gravity = Vec3<Scalar>(-p.g, Scalar(0), Scalar(0));
  return d;
}

/// The validation rule of each JointDrive / JointAmplifier key (the single link's rules).
/// The keys are the names of flatarm::kFields (Ks, Jh, b, fc, Km, Kg, Rm, eta_g, eta_m, vmax,
/// imax), so Status::field names the bad one.
inline constexpr std::array<Field, 11> kDriveFields{Field::Ks,    Field::Jh,   Field::b,   Field::fc,
                                                    Field::Km,    Field::Kg,   Field::Rm,  Field::eta_g,
                                                    Field::eta_m, Field::vmax, Field::imax};

/// The value of drive/amplifier key f of one joint (f one of kDriveFields).
template <class Scalar>
constexpr Scalar* drive_field(JointDrive<Scalar>& d, JointAmplifier<Scalar>& a, Field f) noexcept {
  switch (f) {
    case Field::Ks: return &d.Ks;
    case Field::Jh: return &d.Jh;
    case Field::b: return &d.b;
    case Field::fc: return &d.fc;
    case Field::Km: return &d.Km;
    case Field::Kg: return &d.Kg;
    case Field::Rm: return &d.Rm;
    case Field::eta_g: return &d.eta_g;
    case Field::eta_m: return &d.eta_m;
    case Field::vmax: return &a.vmax;
    case Field::imax: return &a.imax;
    default: return nullptr;
  }
}

}  // namespace flatarm::chain
