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
  Scalar mass{0};                                  ///< [kg]
  Vec3<Scalar> com{Vec3<Scalar>::Zero()};          ///< centre of mass in the link frame [m]
  Mat3<Scalar> inertia{Mat3<Scalar>::Zero()};      ///< about the centre of mass, link-frame axes [kg m^2]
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

}  // namespace flatarm::chain
