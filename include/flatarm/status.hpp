#pragma once
/// @file status.hpp
/// The one status vocabulary of flatarm. The core never throws: every call that can fail
/// returns a Status (Ruckig-style), and every output goes into a caller-owned struct. Planning
/// (rest-to-rest, general boundary conditions, minimum time, sequences, replanning) and the
/// simulator all report with the same Result values.

#include <cstdint>

#include "flatarm/field.hpp"

namespace flatarm {

/// Outcome of a planner, a validation or a simulation.
enum class Result : std::uint8_t {
  Ok = 0,
  // A parameter fails its rule; Status::field names it.
  ParameterNotFinite,      ///< NaN or infinite
  ParameterNotPositive,    ///< Rule::Positive and <= 0
  ParameterNegative,       ///< Rule::NonNegative and < 0
  ParameterNotEfficiency,  ///< Rule::Efficiency and outside (0, 1]
  // Every input is finite and valid, but a quantity derived from them is not representable
  // (overflow to infinity, or underflow to 0 of a product of non-zero factors).
  GravityTorqueOutOfRange,   ///< m g h
  ComplianceOutOfRange,      ///< 1/Ks
  DeflectionGainOutOfRange,  ///< m g h/Ks or JL/Ks
  MotorGainOutOfRange,       ///< Kg Km or 1/(eta_g eta_m Kg Km)
  VoltageGainOutOfRange,     ///< Rm/(eta_g eta_m Kg Km)
  PolynomialOutOfRange,      ///< the polynomial's tables y^(r) (t2 - t1)^r
  FeedForwardOutOfRange,     ///< the torque, current or voltage of the move
  // Boundary conditions and times.
  NonFiniteBoundary,  ///< a boundary condition is NaN or infinite
  NonFiniteTime,      ///< a time is NaN or infinite
  EmptyInterval,      ///< t2 <= t1 (in a sequence: via times not increasing)
  // Limit-aware planning (min_time.hpp).
  InvalidLimits,         ///< a limit is NaN or <= 0
  InvalidOptions,        ///< t_min, t_max, ratio, tolerance or cells out of range
  InfeasibleAtBoundary,  ///< the boundary state itself violates a limit: no duration helps
  InfeasibleInRange,     ///< no duration in [t_min, t_max] meets the limits
  // Via-point sequences (sequence.hpp).
  NoSegments,       ///< no via points
  TooManySegments,  ///< more via points than the sequence holds
  MissingTime,      ///< a via time is NaN (fill_min_times first)
  // The simulator (sim/simulate.hpp; sim::ErrorCode maps onto these and the parameter ones).
  InvalidInput,     ///< bad x0, times, options or no input function
  InputNotFinite,   ///< the input function returned NaN or infinity
  InputFailed,      ///< the input function threw
  SolverFailure,    ///< a SUNDIALS call failed
  TooManySteps,     ///< the step limit was reached
  TooManySwitches,  ///< the friction mode switch limit was reached
  OutOfMemory,      ///< an allocation failed (the compiled parts only; the core never allocates)
  Stopped,          ///< the caller's sample sink asked to stop
  // The elastic chain (chain/model.hpp).
  JointOriginNotFinite,  ///< a joint's origin (rotation or position) is not finite
  JointAxisInvalid,      ///< a joint's axis is zero or not finite
  LinkMassInvalid,       ///< a link's mass is not finite or < 0
  LinkComNotFinite,      ///< a link's centre of mass is not finite
  LinkInertiaNotFinite,  ///< a link's inertia is not finite
  GravityNotFinite,      ///< the chain's gravity vector is not finite
};

/// The last Result (for tables and tests that walk every value).
inline constexpr Result kLastResult = Result::GravityNotFinite;

/// Outcome of a call: what, the parameter field it concerns (Field::none if none), the
/// segment of a sequence and the joint of a chain (-1 if none). Every planner, single link or
/// chain, returns it. Four bytes, trivially copyable: returned in one register (a six-byte
/// Status made plan() a quarter slower on x86-64), hence the bit-fields.
struct Status {
  static constexpr int kMaxSegment = 2047;  ///< the largest segment index it holds
  static constexpr int kMaxJoint = 7;       ///< the largest joint index it holds

  constexpr Status(Result r = Result::Ok, Field f = Field::none, int segment_index = -1,
                   int joint_index = -1) noexcept
      : result(r),
        field(f),
        segment(static_cast<std::int16_t>(segment_index)),
        joint(static_cast<std::int16_t>(joint_index)) {}

  Result result;
  Field field;
  std::int16_t segment : 12;  ///< 0-based segment of a sequence, -1 if none
  std::int16_t joint : 4;     ///< 0-based joint of a chain, in chain order, -1 if none
  constexpr bool ok() const noexcept { return result == Result::Ok; }
};

constexpr bool operator==(const Status& a, const Status& b) noexcept {
  return a.result == b.result && a.field == b.field && a.segment == b.segment && a.joint == b.joint;
}
constexpr bool operator!=(const Status& a, const Status& b) noexcept { return !(a == b); }

/// A parameter fails its rule (Status::field says which).
constexpr bool is_parameter_error(Result r) noexcept {
  return r >= Result::ParameterNotFinite && r <= Result::ParameterNotEfficiency;
}

/// A quantity derived from valid inputs is out of range.
constexpr bool is_range_error(Result r) noexcept {
  return r >= Result::GravityTorqueOutOfRange && r <= Result::FeedForwardOutOfRange;
}

/// Where a sample lies relative to the planned interval [t1, t2].
enum class Phase : std::uint8_t {
  Before = 0,   ///< t < t1: the start jet is held
  Moving,       ///< t1 <= t <= t2: the polynomial is evaluated
  After,        ///< t > t2: the end jet is held
  InvalidTime,  ///< t is NaN or infinite: the start jet is written, nothing else is trusted
};

/// Human-readable text for a Result (static storage, no allocation). The parameter results
/// read as the requirement ("must be > 0"), to follow "parameter NAME".
constexpr const char* describe(Result r) noexcept {
  switch (r) {
    case Result::Ok: return "ok";
    case Result::ParameterNotFinite: return "must be finite";
    case Result::ParameterNotPositive: return "must be > 0";
    case Result::ParameterNegative: return "must be >= 0";
    case Result::ParameterNotEfficiency: return "must be in (0, 1]";
    case Result::GravityTorqueOutOfRange: return "m g h is out of range (overflow or underflow)";
    case Result::ComplianceOutOfRange: return "1/Ks is out of range (overflow or underflow)";
    case Result::DeflectionGainOutOfRange: return "m g h/Ks or JL/Ks is out of range (overflow or underflow)";
    case Result::MotorGainOutOfRange:
      return "Kg Km or 1/(eta_g eta_m Kg Km) is out of range (overflow or underflow)";
    case Result::VoltageGainOutOfRange:
      return "Rm/(eta_g eta_m Kg Km) is out of range (overflow or underflow)";
    case Result::PolynomialOutOfRange:
      return "the polynomial's derivative tables y^(r) (t2 - t1)^r overflow (boundary derivatives or "
             "duration "
             "out of range)";
    case Result::FeedForwardOutOfRange:
      return "the feed-forward torque, current or voltage of the move overflows";
    case Result::NonFiniteBoundary: return "boundary condition is not finite";
    case Result::NonFiniteTime: return "t1 or t2 is not finite";
    case Result::EmptyInterval: return "t2 must be greater than t1";
    case Result::InvalidLimits: return "a limit is not positive";
    case Result::InvalidOptions: return "invalid search options";
    case Result::InfeasibleAtBoundary: return "a boundary state violates a limit";
    case Result::InfeasibleInRange: return "no duration in the search range meets the limits";
    case Result::NoSegments: return "no via points";
    case Result::TooManySegments: return "more via points than segments";
    case Result::MissingTime: return "a via point has no time";
    case Result::InvalidInput: return "invalid input";
    case Result::InputNotFinite: return "input not finite";
    case Result::InputFailed: return "input function failed";
    case Result::SolverFailure: return "solver failure";
    case Result::TooManySteps: return "too many steps";
    case Result::TooManySwitches: return "too many friction mode switches";
    case Result::OutOfMemory: return "out of memory";
    case Result::Stopped: return "stopped by the sample sink";
    case Result::JointOriginNotFinite: return "joint origin is not finite";
    case Result::JointAxisInvalid: return "joint axis is zero or not finite";
    case Result::LinkMassInvalid: return "link mass must be finite and >= 0";
    case Result::LinkComNotFinite: return "link centre of mass is not finite";
    case Result::LinkInertiaNotFinite: return "link inertia is not finite";
    case Result::GravityNotFinite: return "gravity is not finite";
  }
  return "unknown result";
}

constexpr const char* describe(const Status& s) noexcept { return describe(s.result); }

constexpr const char* describe(Phase p) noexcept {
  switch (p) {
    case Phase::Before: return "before";
    case Phase::Moving: return "moving";
    case Phase::After: return "after";
    case Phase::InvalidTime: return "invalid time";
  }
  return "unknown phase";
}

}  // namespace flatarm
