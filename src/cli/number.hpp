#pragma once
/// @file number.hpp
/// Strict parsing of the numbers users type (options, --set values).

#include <string>
#include <string_view>

namespace flatarm::cli {

/// Parses the whole of `text` as a finite decimal number (std::from_chars, so the same
/// shortest-round-trip digits that flatarm prints read back to the same bits). A leading '+'
/// is allowed; whitespace, trailing characters, hex, NaN and infinities are not; nor is a
/// literal whose magnitude overflows or underflows a double (1e400, 1e-400): rounding it to
/// infinity or zero would silently change what was asked for.
/// Returns false and leaves `out` alone when the text is not such a number.
bool parse_finite(std::string_view text, double& out) noexcept;

/// Why parse_finite refused `text`, for a message "'TEXT' <reason>": "is not a finite
/// number", "overflows (|x| > 1.8e308)" or "underflows (0 < |x| < 2.2e-308, ...)".
std::string number_problem(std::string_view text);

}  // namespace flatarm::cli
