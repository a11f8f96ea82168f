#pragma once
/// @file limit_options.hpp
/// Plan options for limit-aware planning: --min-time with --vmax/--tau-max/--alpha-max/--imax,
/// and via points (--via Y[@T], --waypoints FILE). Parsed here; resolve_plan() calls in.

#include <string>
#include <vector>

#include "flatarm/limits.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/sequence.hpp"

namespace CLI {
class App;
}

namespace flatarm::cli {

/// Most segments a plan takes (via points + 1; the sequence is a fixed-size generator, and a
/// Plan holds it twice, double and float, so this keeps a Plan at about 50 kB).
inline constexpr int kMaxSegments = 32;

/// A via-point sequence when --via/--waypoints were given (else `active` is false).
struct PlanSequence {
  bool active{false};
  Sequence<double, kMaxSegments> d{};
  Sequence<float, kMaxSegments> f{};
};

/// As typed (text; empty means "not given").
struct LimitOptions {
  bool min_time{false};          ///< --min-time: choose the shortest duration under the limits
  std::string vmax;              ///< --vmax [V] (default: the vmax parameter)
  std::string tau_max;           ///< --tau-max [N m]
  std::string alpha_max;         ///< --alpha-max [rad]
  std::string imax;              ///< --imax [A]
  std::vector<std::string> via;  ///< --via Y[@T], repeatable, in order
  std::string waypoints;         ///< --waypoints FILE: one "Y[@T]" per line, '#' comments
};

void add_limit_options(CLI::App& app, LimitOptions& o);

/// True when the plan needs limits (minimum time for the move or for a via segment).
bool needs_limits(const LimitOptions& o);

/// The limits: |V| <= --vmax or the amplifier's vmax parameter; the others only when given.
bool parse_limits(const LimitOptions& o, const Amplifier<double>& amp, Limits<double>& lim,
                  std::string& error);

/// --via and then --waypoints, in order; a point without a time gets NaN (minimum time).
bool resolve_vias(const LimitOptions& o, std::vector<Via<double>>& via, std::string& error);

/// "Y" or "Y@T" (finite numbers). `where` prefixes messages.
bool parse_via(const std::string& text, const std::string& where, Via<double>& out, std::string& error);

/// Why no duration exists, for the user ("...: voltage needs 9.36 V > 8 V at any speed").
std::string explain(const MinTime<double>& mt, const Limits<double>& lim);

}  // namespace flatarm::cli
