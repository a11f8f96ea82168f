#pragma once
// Column helpers for the feed-forward CSV.

#include <cmath>
#include <string>

#include "cli_test.hpp"

namespace flatarm::test {

enum Column { kT = 0, kY = 1, kYdot = 2, kTorque = 10, kVoltage = 11 };

/// max |column| over the rows.
inline double max_abs(const Csv<double>& csv, int column) {
  double m = 0;
  for (const auto& row : csv.rows) m = std::fmax(m, std::fabs(row[column]));
  return m;
}

/// The number after `key` in `text` (e.g. "minimum duration "), NaN when absent.
inline double number_after(const std::string& text, const std::string& key) {
  const auto pos = text.find(key);
  if (pos == std::string::npos) return std::nan("");
  return std::stod(text.substr(pos + key.size()));
}

}  // namespace flatarm::test
