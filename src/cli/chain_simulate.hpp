#pragma once
/// @file chain_simulate.hpp
/// `flatarm simulate --robot FILE.urdf --joints FILE.toml ...`: the chain's feed-forward (or the
/// rigid computed torque, or 0 V) on the chain's reference plant (flatarm::sim::simulate_chain).
/// The single-link simulate hands over to run_chain_simulate() when --robot is given.

#include <ostream>
#include <string>
#include <vector>

#include "plan_options.hpp"

namespace CLI {
class App;
}

namespace flatarm::cli {

/// The options only the chain has (bound by add_chain_simulate_options()).
struct ChainSimulateOptions {
  std::string robot;         ///< --robot FILE.urdf
  std::string joints;        ///< --joints FILE.toml
  std::string plant_joints;  ///< --plant-joints FILE.toml: the plant's drives over the planner's
  std::string gravity;       ///< --gravity X,Y,Z in the root frame (default 0,0,-9.81)
  /// Any of them given: the chain's simulate runs (and says what is missing).
  bool active() const noexcept {
    return !robot.empty() || !joints.empty() || !plant_joints.empty() || !gravity.empty();
  }
};

void add_chain_simulate_options(CLI::App& app, ChainSimulateOptions& o);

/// The single-link simulate's options, as typed, that the chain shares.
struct SimulateText {
  const PlanOptions& plan;  ///< --from/--to are Q1,...,QN here; --set is JOINT.KEY=VALUE
  const std::string& input;
  const std::string& x0;
  const std::string& t_end;
  const std::string& plant_params;  ///< --plant-params: not for a chain (--plant-joints)
  const std::vector<std::string>& plant_sets;
  const std::string& rtol;
  const std::string& atol;
  const std::string& method;
  const std::string& tanh_velocity;
  bool zoh;
  const std::string& output;
};

int run_chain_simulate(const ChainSimulateOptions& chain, const SimulateText& s, std::ostream& out,
                       std::ostream& err);

}  // namespace flatarm::cli
