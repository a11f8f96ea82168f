#pragma once
/// @file feedforward_csv.hpp
/// The feed-forward CSV columns: the flat output's jet, the states and the inputs (SI units).

#include "csv.hpp"
#include "flatarm/generator.hpp"

namespace flatarm::cli {

inline constexpr const char* kFeedforwardHeader =
    "t,y,y_dot,y_ddot,y_d3,y_d4,theta,theta_dot,alpha,alpha_dot,torque,voltage";

/// Appends the fields of kFeedforwardHeader for one sample (no end of row, so callers may
/// add columns).
template <class Scalar>
void append_feedforward(CsvBuffer& csv, const Sample<Scalar>& s) {
  csv.field(s.t);
  for (const Scalar v : s.y) csv.field(v);
  csv.field(s.x.theta);
  csv.field(s.x.theta_dot);
  csv.field(s.x.alpha);
  csv.field(s.x.alpha_dot);
  csv.field(s.x.torque);
  csv.field(s.x.voltage);
}

}  // namespace flatarm::cli
