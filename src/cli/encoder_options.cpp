#include "encoder_options.hpp"

#include <cmath>

#include "number.hpp"

namespace flatarm::cli {

namespace {

bool parse(const std::string& text, const char* option, double& out, std::string& error) {
  if (parse_finite(text, out)) return true;
  error = std::string(option) + ": '" + text + "' " + number_problem(text);
  return false;
}

}  // namespace

bool parse_encoder_options(const std::string& counts_text, const std::string& noise_text,
                           const std::string& seed_text, std::uint32_t& counts, double& noise,
                           std::uint64_t& seed, std::string& error) {
  if (!counts_text.empty()) {
    double v = 0;
    if (!parse(counts_text, "--encoder-counts", v, error)) return false;
    if (v < 0 || v != std::floor(v) || v > 1e9) {
      error = "--encoder-counts: '" + counts_text + "' is not a whole number in [0, 1e9]";
      return false;
    }
    counts = static_cast<std::uint32_t>(v);
  }
  if (!noise_text.empty()) {
    if (!parse(noise_text, "--noise", noise, error)) return false;
    if (noise < 0) {
      error = "--noise: must be >= 0";
      return false;
    }
  }
  if (!seed_text.empty()) {
    double v = 0;
    if (!parse(seed_text, "--seed", v, error)) return false;
    // Integers beyond 2^53 are not all representable as the double parsed.
    if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) {
      error = "--seed: '" + seed_text + "' is not a whole number >= 0";
      return false;
    }
    seed = static_cast<std::uint64_t>(v);
  }
  return true;
}

}  // namespace flatarm::cli
