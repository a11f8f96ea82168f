#pragma once
/// @file status.hpp
/// Result codes of the real-time core. The core never throws: every call that can fail
/// returns one of these (Ruckig-style), and every output goes into a caller-owned struct.

#include <cstdint>

namespace flatarm {

/// Outcome of planning (building a polynomial or a generator).
enum class Result : std::uint8_t {
  Ok = 0,
  InvalidParameter,   ///< a physical parameter failed validation; see Status::field
  NonFiniteBoundary,  ///< a boundary condition is NaN or infinite
  NonFiniteTime,      ///< t1 or t2 is NaN or infinite
  EmptyInterval,      ///< t2 <= t1
};

/// Where a sample lies relative to the planned interval [t1, t2].
enum class Phase : std::uint8_t {
  Before = 0,   ///< t < t1: the start jet is held
  Moving,       ///< t1 <= t <= t2: the polynomial is evaluated
  After,        ///< t > t2: the end jet is held
  InvalidTime,  ///< t is NaN or infinite: the start jet is written, nothing else is trusted
};

/// Human-readable text for a Result (static storage, no allocation).
constexpr const char* describe(Result r) noexcept {
  switch (r) {
    case Result::Ok: return "ok";
    case Result::InvalidParameter: return "invalid parameter";
    case Result::NonFiniteBoundary: return "boundary condition is not finite";
    case Result::NonFiniteTime: return "t1 or t2 is not finite";
    case Result::EmptyInterval: return "t2 must be greater than t1";
  }
  return "unknown result";
}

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
