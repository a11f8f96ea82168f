#pragma once
/// @file number.hpp
/// Strict parsing of the numbers users type (options, --set values).

#include <string_view>

namespace flatarm::cli {

/// Parses the whole of `text` as a finite decimal number (std::from_chars, so the same
/// shortest-round-trip digits that flatarm prints read back to the same bits). A leading '+'
/// is allowed; whitespace, trailing characters, hex, NaN and infinities are not.
/// Returns false and leaves `out` alone when the text is not such a number.
bool parse_finite(std::string_view text, double& out) noexcept;

}  // namespace flatarm::cli
