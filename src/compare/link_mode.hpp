#pragma once
/// @file link_mode.hpp
/// The link's vibration mode from the model linearised about a target angle, which the
/// input shapers are tuned to.

#include "flatarm/parameters.hpp"

namespace flatarm::compare {

/// A second-order mode: natural frequency omega [rad/s] = 2 pi f, damping ratio zeta.
struct Mode {
  double omega;
  double f;
  double zeta;
};

/// The link mode with the motor held still, about y = y_target:
///   JL y'' + (Ks - m g h cos y_target) (y - y_target) = 0   (from JL y'' + Ks (y - theta) - mgh sin y = 0)
/// so omega^2 = (Ks - mgh cos y_target)/JL and zeta = 0: the model has no damping on the link
/// side. This is the mode that rings after a move, when Coulomb friction holds the motor.
Mode clamped_link_mode(const Parameters<double>& p, double y_target);

/// The oscillatory mode of the full linearised plant (theta, theta', alpha, alpha') with the
/// motor slipping and driven by a constant voltage: viscous friction b and the amplifier's
/// back-emf (Kg Km)^2/Rm damp the motor and, through the spring, the link. Coulomb friction
/// is a constant torque while slipping and drops out of the linearisation.
Mode slipping_link_mode(const Parameters<double>& p, double y_target);

/// The same with a PD on the motor angle closing the loop, V = -kp theta - kd theta' (about
/// the target): a stiffer motor loop holds the motor harder and takes the link's damping away.
Mode closed_loop_link_mode(const Parameters<double>& p, double y_target, double kp, double kd);

}  // namespace flatarm::compare
