#pragma once
/// @file plan_limits.hpp
/// Resolving the limit-aware plan options (limit_options.hpp) into a Plan: the minimum
/// duration for --min-time, the via-point sequence, and sampling that covers both.

#include <string>

#include "plan_options.hpp"

namespace flatarm::cli {

/// Called by resolve_plan once from, to, t1 and the parameters are known: sets plan.t2 for
/// --min-time, builds plan.sequence for via points (plan.t2 = the sequence's end) and writes
/// what was chosen to plan.info (for stderr). Returns false with a message.
bool resolve_limits(const PlanOptions& o, Plan& plan, std::string& error);

/// Each line of `text` with `prefix`, newline-terminated ("" for empty text).
std::string prefix_lines(const std::string& prefix, const std::string& text);

/// The plan's feed-forward at t in Scalar (through with_feedforward).
template <class Scalar>
Phase sample_plan(const Plan& plan, Scalar t, Sample<Scalar>& s) noexcept {
  return with_feedforward<Scalar>(plan, [&](const auto& ff) noexcept { return ff.sample(t, s); });
}

}  // namespace flatarm::cli
