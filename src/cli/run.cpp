#include "run.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <string>

#include "command.hpp"

namespace flatarm::cli {

namespace {
bool is_subcommand(const Commands& commands, const char* name) {
  for (const auto& entry : commands.entries())
    if (entry.first->check_name(name)) return true;
  return false;
}
}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app{"flatarm: flatness-based feed-forward for a vertical flexible-joint arm", "flatarm"};
    app.set_version_flag("--version", FLATARM_VERSION);
    app.require_subcommand(1);
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
      return std::string("flatarm: ") + e.what() + "\nRun with --help for more information.\n";
    });
    Commands commands;
    add_all_commands(app, commands);
    if (argc > 1 && argv[1][0] != '-' && !is_subcommand(commands, argv[1])) {
      err << "flatarm: unknown subcommand '" << argv[1] << "' (known:";
      for (const auto& entry : commands.entries()) err << ' ' << entry.first->get_name();
      err << ")\nRun with --help for more information.\n";
      return kExitUsage;
    }
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // CLI11 prints --help to `out` (status 0) and errors to `err`; every error is status 2.
      const int status = app.exit(e, out, err);
      return status == 0 ? kExitOk : kExitUsage;
    }
    for (const auto& [sub, handler] : commands.entries())
      if (sub->parsed()) return handler(out, err);
    err << "flatarm: no subcommand\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    err << "flatarm: out of memory\n";  // a resource failure, not an internal error
  } catch (const std::exception& e) { err << "flatarm: internal error: " << e.what() << "\n"; } catch (...) {
    err << "flatarm: internal error\n";
  }
  return kExitInternal;
}

}  // namespace flatarm::cli
