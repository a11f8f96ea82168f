#pragma once
/// @file encoder_options.hpp
/// --encoder-counts N, --noise SIGMA and --seed N: the simulated encoders of `flatarm simulate
/// --control tracking` and `flatarm identify --record` (sim::Measurement's arguments).

#include <cstdint>
#include <string>

namespace flatarm::cli {

/// Parses the three options' texts; an empty text leaves its value unchanged (the default).
/// False with a message naming the option.
bool parse_encoder_options(const std::string& counts_text, const std::string& noise_text,
                           const std::string& seed_text, std::uint32_t& counts, double& noise,
                           std::uint64_t& seed, std::string& error);

}  // namespace flatarm::cli
