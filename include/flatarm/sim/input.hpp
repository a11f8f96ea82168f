#pragma once
/// @file input.hpp
/// What drives the simulated plant: any function of time, voltage or motor-side torque,
/// plus the times where it may jump (the simulator restarts CVODE there).

#include <functional>
#include <vector>

#include "flatarm/generator.hpp"
#include "flatarm/sign_changes.hpp"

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

/// The breakpoints of a feed-forward: its start and end, the trajectory's breakpoints (segment
/// joins, a replanning switch) and every time where a planned motor rate changes sign (there
/// the Coulomb term of the feed-forward jumps by 2 fc). Any FeedForward, float or double.
template <class FF>
std::vector<double> feedforward_breakpoints(const FF& ff) {
  using Scalar = typename FF::Scalar;
  std::vector<double> out;
  out.push_back(static_cast<double>(ff.t_start()));
  const int joins = ff.trajectory().breakpoints(nullptr, 0);
  if (joins > 0) {
    std::vector<Scalar> bp(static_cast<std::size_t>(joins));
    ff.trajectory().breakpoints(bp.data(), joins);
    for (Scalar t : bp) out.push_back(static_cast<double>(t));
  }
  for_each_sign_change(ff, [&out](Scalar t, int) { out.push_back(static_cast<double>(t)); });
  out.push_back(static_cast<double>(ff.t_end()));
  return out;
}

/// A single-link feed-forward's voltage (kind Voltage) or torque (kind Torque), sampled at
/// Scalar(t), with feedforward_breakpoints(). Any FeedForward whose arm has one motor
/// (Generator, Sequence, Replanned; float or double). The feed-forward is copied.
template <class FF>
Input feedforward_input(const FF& ff, InputKind kind = InputKind::Voltage) {
  static_assert(FF::ArmType::kMotors == 1, "the simulated plant has one motor");
  using Scalar = typename FF::Scalar;
  Input in;
  in.kind = kind;
  in.value = [ff, kind](double t) {
    typename FF::SampleType s;
    ff.sample(static_cast<Scalar>(t), s);
    return static_cast<double>(kind == InputKind::Voltage ? s.x.voltage : s.x.torque);
  };
  in.breakpoints = feedforward_breakpoints(ff);
  return in;
}

/// `in` sampled at t0 + k period (k = 0, 1, ...) and held until the next sample, as a digital
/// controller outputs it; every sample time up to t_end is a breakpoint. Before t0: in(t0).
Input zero_order_hold(Input in, double t0, double period, double t_end);

/// Times in (t1, t2) where the planned theta' changes sign, ascending, to ~1 ulp
/// (for_each_sign_change on the generator).
std::vector<double> theta_dot_sign_changes(const Generatord& generator);

}  // namespace flatarm::sim
