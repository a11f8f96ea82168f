#pragma once
/// @file plan_limits.hpp
/// Resolving the limit-aware plan options (limit_options.hpp) into a Plan: the minimum
/// duration for --min-time, the via-point sequence, and sampling that covers both.

#include <string>

#include "plan_options.hpp"

namespace flatarm::sim {
struct Input;
}

namespace flatarm::cli {

/// Called by resolve_plan once from, to, t1 and the parameters are known: sets plan.t2 for
/// --min-time, builds plan.sequence for via points (plan.t2 = the sequence's end) and writes
/// what was chosen to plan.info (for stderr). Returns false with a message.
bool resolve_limits(const PlanOptions& o, Plan& plan, std::string& error);

/// Each line of `text` with `prefix`, newline-terminated ("" for empty text).
std::string prefix_lines(const std::string& prefix, const std::string& text);

/// The plan's feed-forward at t: the sequence when there is one, else the generator.
template <class Scalar>
Phase sample_plan(const Plan& plan, Scalar t, Sample<Scalar>& s) noexcept {
  if (plan.sequence.active) {
    if constexpr (std::is_same_v<Scalar, float>)
      return plan.sequence.f.sample(t, s);
    else
      return plan.sequence.d.sample(t, s);
  }
  return plan.generator<Scalar>().sample(t, s);
}

/// The simulator's input for a via-point sequence (voltage; float arithmetic when the plan's
/// scalar is float), breakpoints at every joint and every planned theta' sign change.
sim::Input sequence_feedforward_input(const Plan& plan);

}  // namespace flatarm::cli
