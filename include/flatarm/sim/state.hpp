#pragma once
/// @file state.hpp
/// The simulated plant's state and the friction regime it is in.

namespace flatarm::sim {

/// State of the arm, SI units: motor angle and rate, joint deflection and its rate.
/// The link angle is y = theta + alpha.
struct PlantState {
  double theta{};
  double theta_dot{};
  double alpha{};
  double alpha_dot{};
};

/// Coulomb regime of the motor joint.
enum class FrictionMode {
  None,          ///< fc = 0 (or the smoothed tanh model): no switching
  Stuck,         ///< theta' == 0, static friction holds the motor, the link still moves
  SlipPositive,  ///< theta' > 0, F_c = +fc
  SlipNegative,  ///< theta' < 0, F_c = -fc
};

constexpr const char* describe(FrictionMode m) noexcept {
  switch (m) {
    case FrictionMode::None: return "none";
    case FrictionMode::Stuck: return "stuck";
    case FrictionMode::SlipPositive: return "slip+";
    case FrictionMode::SlipNegative: return "slip-";
  }
  return "unknown";
}

}  // namespace flatarm::sim
