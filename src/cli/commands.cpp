// The registration point: one line per subcommand, in the order `flatarm --help` lists them.
// Each subcommand's own file (<name>_command.cpp) defines its add_<name>_command.
#include "command.hpp"

namespace flatarm::cli {

void add_plan_command(CLI::App& app, Commands& commands);
void add_params_command(CLI::App& app, Commands& commands);
void add_simulate_command(CLI::App& app, Commands& commands);
void add_compare_command(CLI::App& app, Commands& commands);
void add_identify_command(CLI::App& app, Commands& commands);

void add_all_commands(CLI::App& app, Commands& commands) {
  add_plan_command(app, commands);
  add_params_command(app, commands);
  add_simulate_command(app, commands);
  add_compare_command(app, commands);
  add_identify_command(app, commands);
}

}  // namespace flatarm::cli
