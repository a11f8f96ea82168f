#pragma once
/// @file feedforward.hpp
/// The generator as a pair: a flat-output trajectory (trajectory.hpp) and an arm model's
/// inverse. Any trajectory drives any arm model whose flat output it produces; the single
/// link (model.hpp, inverse.hpp) and the elastic chain plug in the same way.
///
/// An arm model A provides
///   using Scalar = ...; using Flat = ...;   // Flat as the trajectory's
///   using State = ...;                      // states and inputs at one instant
///   static constexpr int kMotors;           // motors with Coulomb friction
///   void inverse(const Flat& y, State& x) const noexcept;     // states and inputs from y
///   Scalar motor_rate(const State& x, int j) const noexcept;  // theta'_j: its sign switches
///                                                             // motor j's Coulomb term

#include <type_traits>

#include "flatarm/status.hpp"
#include "flatarm/trajectory.hpp"

namespace flatarm {

/// One sample of a feed-forward: time, flat-output jet, states and inputs, phase.
/// No default member initialisers: sample() writes every member, and zeroing them first in
/// every control cycle costs (flatarm_bench, the firmware check); `Sample s{}` zeros them.
template <class Scalar, class Flat, class State>
struct BasicSample {
  Scalar t;
  Flat y;   ///< flat output and its derivatives up to order 4
  State x;  ///< states and inputs from the inverse
  Phase phase;
};

/// Trajectory + arm model. Real-time: sample() is one trajectory evaluation and one inverse.
template <class Trajectory, class Arm>
class FeedForward {
  static_assert(is_trajectory_v<Trajectory>, "Trajectory does not model the trajectory concept");
  static_assert(std::is_same_v<typename Trajectory::Flat, typename Arm::Flat>,
                "the trajectory's flat output is not the arm model's");

 public:
  using Scalar = typename Trajectory::Scalar;
  using Flat = typename Trajectory::Flat;
  using State = typename Arm::State;
  using SampleType = BasicSample<Scalar, Flat, State>;
  using TrajectoryType = Trajectory;
  using ArmType = Arm;

  FeedForward() = default;
  FeedForward(const Trajectory& trajectory, const Arm& arm) noexcept : trajectory_(trajectory), arm_(arm) {}

  /// The feed-forward at time t, written into out. Returns out.phase.
  Phase sample(Scalar t, SampleType& out) const noexcept {
    out.t = t;
    out.phase = trajectory_.evaluate(t, out.y);
    arm_.inverse(out.y, out.x);
    return out.phase;
  }

  const Trajectory& trajectory() const noexcept { return trajectory_; }
  const Arm& arm() const noexcept { return arm_; }
  Scalar t_start() const noexcept { return trajectory_.t_start(); }
  Scalar t_end() const noexcept { return trajectory_.t_end(); }

 protected:
  Trajectory trajectory_{};
  Arm arm_{};
};

}  // namespace flatarm
