#pragma once
/// @file strategy.hpp
/// The motor-voltage strategies compared: each maps (t, measured motor state) to V.

#include <string>
#include <vector>

#include "flatarm/generator.hpp"
#include "flatarm/parameters.hpp"
#include "rigid.hpp"

namespace flatarm::compare {

enum class StrategyKind { Flat, FlatFeedback, FlatTracking, Rigid, RigidZV, RigidZVD, RigidZVDFeedback };

inline constexpr StrategyKind kAllStrategies[] = {
    StrategyKind::Flat,    StrategyKind::FlatFeedback, StrategyKind::FlatTracking,    StrategyKind::Rigid,
    StrategyKind::RigidZV, StrategyKind::RigidZVD,     StrategyKind::RigidZVDFeedback};

/// "flat", "flat+fb", "flat+tracking", "rigid", "rigid+ZV", "rigid+ZVD", "rigid+ZVD+fb".
/// flat+tracking is the core's closed loop (flatarm/tracker.hpp) with 4096-count encoders on
/// theta and alpha. rigid+ZVD+fb is the practitioner's usual stack (shaped trajectory, computed
/// torque, PD on the motor), added so that feedback is compared on both feed-forwards; it uses
/// the same gains as flat+fb.
const char* strategy_name(StrategyKind k);

/// A rest-to-rest move of the flat output from y1 to y2 starting at t = 0.
struct Move {
  std::string name;
  double y1{};
  double y2{};
  double duration{};
};

/// PD on the motor angle: V = V_ff + kp (theta* - theta) + kd (theta*' - theta').
struct Gains {
  double kp;  ///< [V/rad]
  double kd;  ///< [V s/rad]
};

/// Pole placement on the rigid motor model seen by the amplifier,
///   (Jh + JL) theta'' + (b + (Kg Km)^2/Rm) theta' = (Kg Km/Rm) V,
/// for closed-loop poles at -p_slow and -p_fast; p_slow + p_fast = B/J gives kd = 0.
Gains place_poles(const Parameters<double>& planner, double p_slow, double p_fast);

/// The gains used by the study: kd = 0 and the slow pole at half the clamped link mode (see
/// the .cpp and docs/comparison.md for why).
Gains default_gains(const Parameters<double>& planner);

/// The measured motor state the feedback uses (the paper assumes theta is measured).
struct MotorMeasurement {
  double theta;
  double theta_dot;
};

/// One strategy planned for one move with the planner's (nominal) parameters.
class Strategy {
 public:
  /// Throws std::invalid_argument when the plan fails.
  Strategy(StrategyKind kind, const Parameters<double>& planner, const Move& move, const Gains& gains);

  StrategyKind kind() const { return kind_; }
  /// Whether voltage() depends on the measurement (then the loop is closed).
  bool uses_measurement() const {
    return kind_ == StrategyKind::FlatFeedback || kind_ == StrategyKind::RigidZVDFeedback ||
           kind_ == StrategyKind::FlatTracking;
  }
  /// The flat plan (every strategy plans it; the flat ones use it).
  const Generator<double>& flat() const { return flat_; }
  /// V = feedforward(t) + correction(t, m).
  double voltage(double t, const MotorMeasurement& m) const { return feedforward(t) + correction(t, m); }
  /// The open-loop part of V (the whole of it for every strategy but flat+fb).
  double feedforward(double t) const;
  /// The feedback part: 0 unless uses_measurement().
  double correction(double t, const MotorMeasurement& m) const;
  /// Times where feedforward() may jump (the Coulomb term's sign changes) or lose smoothness.
  std::vector<double> breakpoints() const;
  /// The flat output y the strategy intends at t (for the shaped ones: the shaped reference).
  double reference(double t) const;
  /// +1, -1 or 0: the sign of the planned motion.
  double start_direction() const { return move_.y2 > move_.y1 ? 1.0 : move_.y2 < move_.y1 ? -1.0 : 0.0; }
  /// When the commanded motion ends (the move plus the shaper's length).
  double end_time() const;

 private:
  bool is_flat() const {
    return kind_ == StrategyKind::Flat || kind_ == StrategyKind::FlatFeedback ||
           kind_ == StrategyKind::FlatTracking;
  }
  StrategyKind kind_;
  Move move_;
  Parameters<double> planner_;
  Gains gains_;
  Generator<double> flat_;
  ShapedReference rigid_;
};

}  // namespace flatarm::compare
