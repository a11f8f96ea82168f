#pragma once
/// @file chain_plan.hpp
/// `flatarm plan --robot FILE.urdf --joints FILE.toml --from Q1,...,QN --to Q1,...,QN`: the
/// feed-forward of an N-joint elastic chain (rest-to-rest), one CSV column group per joint.
/// The move options (--t1, --t2|--duration, --rate, --hold, --scalar, --output) are the single
/// link's; --set takes JOINT.KEY=VALUE; --gravity X,Y,Z overrides (0, 0, -9.81) in the root
/// link's frame. Single-link-only options (--params, limits, via points) are refused.

#include <ostream>
#include <string>

#include "plan_options.hpp"

namespace CLI {
class App;
}

namespace flatarm::cli {

struct ChainPlanOptions {
  std::string robot;       ///< --robot FILE.urdf
  std::string joints;      ///< --joints FILE.toml
  std::string gravity;     ///< --gravity X,Y,Z (empty: (0, 0, -9.81))
  CLI::App* app{nullptr};  ///< the subcommand, to tell which options were given
};

/// Adds --robot, --joints and --gravity to `plan`.
void add_chain_plan_options(CLI::App& app, ChainPlanOptions& o);

/// True when any chain option was given: then run_chain_plan handles the command.
bool chain_plan_requested(const ChainPlanOptions& o) noexcept;

/// Plans and writes the chain's CSV (header `t`, then per joint J in chain order
/// J.y,J.y_dot,J.y_ddot,J.y_d3,J.y_d4,J.theta,J.theta_dot,J.alpha,J.alpha_dot,J.torque,J.voltage).
/// Bad input: message on `err`, kExitUsage, nothing written.
int run_chain_plan(const PlanOptions& plan, const ChainPlanOptions& chain, const std::string& output,
                   std::ostream& out, std::ostream& err);

}  // namespace flatarm::cli
