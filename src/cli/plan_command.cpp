// `flatarm plan`: the feed-forward of one move as CSV.
#include <CLI/CLI.hpp>

#include <memory>

#include "chain_plan.hpp"
#include "command.hpp"
#include "feedforward_csv.hpp"
#include "plan_limits.hpp"
#include "plan_options.hpp"
#include "run.hpp"

namespace flatarm::cli {

namespace {

struct PlanCommand {
  PlanOptions plan;
  std::string output;
  ChainPlanOptions chain;  ///< --robot, --joints, --gravity (chain_plan.hpp)
};

/// Samples in Scalar at the grid's times (computed in double, then rounded once to Scalar).
template <class Scalar>
bool write_samples(const Plan& plan, Output& sink) {
  return write_rows(sink, kFeedforwardHeader, plan.grid.count, [&](CsvBuffer& csv, std::uint64_t k) {
    Sample<Scalar> s{};
    sample_plan(plan, static_cast<Scalar>(plan.grid.time(k)), s);
    append_feedforward(csv, s);
    csv.end_row();
  });
}

int run_plan(const PlanCommand& cmd, std::ostream& out, std::ostream& err) {
  if (chain_plan_requested(cmd.chain)) return run_chain_plan(cmd.plan, cmd.chain, cmd.output, out, err);
  Plan plan;
  std::string error;
  if (!resolve_plan(cmd.plan, plan, error)) {
    err << "flatarm plan: " << error << "\n";
    return kExitUsage;
  }
  Output sink(out);
  if (!sink.open_file(cmd.output, "--output", error)) {
    err << "flatarm plan: " << error << "\n";
    return kExitUsage;
  }
  // A write failure stops the rows early; commit() reports it and removes the temporary.
  if (plan.scalar == ScalarType::Float)
    write_samples<float>(plan, sink);
  else
    write_samples<double>(plan, sink);
  if (!sink.commit(error)) {
    err << "flatarm plan: " << error << "\n";
    return kExitUsage;
  }
  err << prefix_lines("flatarm plan: ", plan.info);
  return kExitOk;
}

}  // namespace

void add_plan_command(CLI::App& app, Commands& commands) {
  auto cmd = std::make_shared<PlanCommand>();
  CLI::App* sub = app.add_subcommand("plan", "write the feed-forward of a move as CSV");
  add_plan_options(*sub, cmd->plan);
  add_output_option(*sub, cmd->output);
  add_chain_plan_options(*sub, cmd->chain);
  commands.add(sub, [cmd](std::ostream& out, std::ostream& err) { return run_plan(*cmd, out, err); });
}

}  // namespace flatarm::cli
