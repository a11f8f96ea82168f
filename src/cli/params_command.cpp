// `flatarm params`: the parameters as a TOML file that --params accepts (Table 1 by default).
#include <CLI/CLI.hpp>

#include <memory>

#include "command.hpp"
#include "output_file.hpp"
#include "params_io.hpp"
#include "run.hpp"

namespace flatarm::cli {

namespace {

struct ParamsCommand {
  ParamSource source;
  std::string output;
};

int run_params(const ParamsCommand& cmd, std::ostream& out, std::ostream& err) {
  ParameterSet<double> p;
  std::string error;
  if (!load_parameters(cmd.source, p, error) || !(error = check_parameters(p)).empty()) {
    err << "flatarm params: " << error << "\n";
    return kExitUsage;
  }
  const std::string text = dump_toml(p);
  Output sink(out);
  if (!sink.open_file(cmd.output, "--output", error)) {
    err << "flatarm params: " << error << "\n";
    return kExitUsage;
  }
  if (!sink.write(text.data(), text.size()) || !sink.commit(error)) {
    err << "flatarm params: " << error << "\n";
    return kExitInternal;  // a resource failure (full disk, file-size limit), not bad input
  }
  return kExitOk;
}

}  // namespace

void add_params_command(CLI::App& app, Commands& commands) {
  auto cmd = std::make_shared<ParamsCommand>();
  CLI::App* sub = app.add_subcommand(
      "params", "print the parameters (Table 1, or --params/--set applied) as TOML for --params");
  add_param_options(*sub, cmd->source);
  add_output_option(*sub, cmd->output);
  commands.add(sub, [cmd](std::ostream& out, std::ostream& err) { return run_params(*cmd, out, err); });
}

}  // namespace flatarm::cli
