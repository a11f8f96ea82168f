#pragma once
/// @file run.hpp
/// The whole `flatarm` command line as a function: testable and fuzzable in-process.

#include <ostream>

namespace flatarm::cli {

/// Exit statuses: 0 success (also --help); 2 bad input (including an output path that cannot
/// be created); 1 a solver or resource failure (out of memory, a write failing for lack of
/// space or a file-size limit) or an internal error.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitUsage = 2;

/// Runs `flatarm argv[1] ...` (argv[0] is the program name). Writes results to `out` and
/// messages to `err`; never calls exit() and lets no exception escape. On any error nothing
/// is written to `out`.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace flatarm::cli
