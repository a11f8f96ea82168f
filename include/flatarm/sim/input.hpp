#pragma once
/// @file input.hpp
/// What drives the simulated plant: any function of time, voltage or motor-side torque,
/// plus the times where it may jump (the simulator restarts CVODE there).

#include <functional>
#include <vector>

#include "flatarm/generator.hpp"

namespace flatarm::sim {

enum class InputKind {
  Voltage,  ///< motor voltage V [V]; tau = eta_g eta_m Kg Km (V - Kg Km theta')/Rm
  Torque,   ///< motor-side torque tau [N m] directly (no amplifier, no back-emf)
};

/// A time function and its known discontinuities. Inside each interval between breakpoints
/// the function must be smooth; at a breakpoint it may jump (the simulator never evaluates it
/// exactly there but uses the one-sided limits, see simulate()).
struct Input {
  InputKind kind{InputKind::Voltage};
  std::function<double(double)> value;  ///< V or N m at time t
  std::vector<double> breakpoints;      ///< any order, duplicates allowed
};

/// 0 V (the motor terminals shorted: back-emf still brakes the motor).
Input zero_voltage();
/// Constant voltage.
Input constant_voltage(double volts);
/// 0 before t_step, volts from t_step on (breakpoint at t_step).
Input voltage_step(double t_step, double volts);
/// Constant motor-side torque (zero: the free, conservative arm when b = fc = 0).
Input constant_torque(double newton_metres);

/// The generator's feed-forward voltage (kind Voltage) or torque (kind Torque). Breakpoints:
/// t1, t2 and every time inside the move where the planned theta' changes sign (there the
/// Coulomb term of the feed-forward jumps by 2 fc). The generator is copied.
Input feedforward_input(const Generatord& generator, InputKind kind = InputKind::Voltage);

/// `in` sampled at t0 + k period (k = 0, 1, ...) and held until the next sample, as a digital
/// controller outputs it; every sample time up to t_end is a breakpoint. Before t0: in(t0).
Input zero_order_hold(Input in, double t0, double period, double t_end);

/// Times in (t1, t2) where the planned theta' changes sign, ascending, to ~1 ulp.
std::vector<double> theta_dot_sign_changes(const Generatord& generator);

}  // namespace flatarm::sim
