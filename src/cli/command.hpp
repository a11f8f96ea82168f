#pragma once
/// @file command.hpp
/// How a subcommand plugs into `flatarm`: it adds itself (and its options) to the app and
/// hands back the function to run when it was chosen. See commands.cpp for the list.

#include <functional>
#include <ostream>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace flatarm::cli {

/// Runs a parsed subcommand; returns the exit status (kExitOk, kExitUsage; see run.hpp).
using Handler = std::function<int(std::ostream& out, std::ostream& err)>;

/// The subcommands of one parse, each with its handler.
class Commands {
 public:
  void add(CLI::App* subcommand, Handler handler) { entries_.emplace_back(subcommand, std::move(handler)); }
  const std::vector<std::pair<CLI::App*, Handler>>& entries() const noexcept { return entries_; }

 private:
  std::vector<std::pair<CLI::App*, Handler>> entries_;
};

/// Registers every subcommand (commands.cpp). A subcommand's file defines
///   void add_<name>_command(CLI::App& app, Commands& commands)
/// that calls app.add_subcommand(...), binds the options to state owned by the handler (a
/// std::shared_ptr captured in it) and ends with commands.add(sub, handler).
void add_all_commands(CLI::App& app, Commands& commands);

}  // namespace flatarm::cli
