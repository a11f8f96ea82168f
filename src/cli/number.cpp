#include "number.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace flatarm::cli {

namespace {

/// from_chars' verdict on `text` (after an optional '+').
std::errc classify(std::string_view text, double& value) noexcept {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return std::errc::invalid_argument;  // "+-1"
  }
  if (text.empty()) return std::errc::invalid_argument;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc{}) return ec;
  if (ptr != end || !std::isfinite(value)) return std::errc::invalid_argument;
  return {};
}

}  // namespace

bool parse_finite(std::string_view text, double& out) noexcept {
  double value = 0;
  if (classify(text, value) != std::errc{}) return false;
  out = value;
  return true;
}

std::string number_problem(std::string_view text) {
  double value = 0;
  if (classify(text, value) != std::errc::result_out_of_range) return "is not a finite number";
  // A well-formed decimal out of range: strtod tells which side (HUGE_VAL or a value near 0).
  const std::string copy(text);
  const double v = std::strtod(copy.c_str(), nullptr);
  if (std::isinf(v)) return "overflows (|x| > 1.8e308)";
  return "underflows (0 < |x| < 4.9e-324: it would be read as 0)";
}

}  // namespace flatarm::cli
