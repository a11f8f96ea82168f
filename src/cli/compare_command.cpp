// `flatarm compare`: the comparison study (strategies x moves x model mismatch) on
// the reference plant, as CSV and a markdown table, plus y(t) traces for plots.
#include <CLI/CLI.hpp>

#include <cmath>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "command.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "params_io.hpp"
#include "run.hpp"
#include "study.hpp"

namespace flatarm::cli {

namespace {

struct CompareCommand {
  ParamSource source;
  std::string csv, markdown, traces, trace_move{"paper"}, trace_mismatch{"Ks=-20"};
  bool quick{false};
  std::vector<std::string> moves, params;
  std::vector<double> levels;  // percent
  unsigned threads{0};
  double dt{1e-3};
  std::optional<double> kp, kd;  // override default_gains()
};

bool parse_mismatch(const std::string& text, compare::Mismatch& out, std::string& error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    error = "--trace-mismatch: expected KEY=PERCENT, got '" + text + "'";
    return false;
  }
  out.param = field_from_name(text.substr(0, eq));
  if (out.param == Field::none) {
    error = "--trace-mismatch: unknown parameter '" + text.substr(0, eq) + "'";
    return false;
  }
  double pct = 0;
  if (!parse_finite(text.substr(eq + 1), pct) || !(pct > -100.0)) {
    error = "--trace-mismatch: '" + text.substr(eq + 1) + "' is not a percentage above -100";
    return false;
  }
  out.error = pct / 100.0;
  return true;
}

/// Most output samples one run may have: every run keeps its trace (4 doubles a sample) and
/// the closed-loop strategies restart CVODE at every sample, so this bounds both memory and
/// time (the default --dt of 1 ms gives about 3500).
inline constexpr double kMaxRunSamples = 1e6;

/// The longest run (commanded motion + shaper + residual window) of any case, or of the
/// traces; `which` names its strategy and move.
double longest_run(const std::vector<compare::Case>& cases, const compare::Move* trace_move,
                   const Parameters<double>& nominal, const compare::Gains& gains,
                   const compare::RunOptions& opt, std::string& which) {
  double longest = 0.0;
  auto consider = [&](compare::StrategyKind k, const compare::Move& mv) {
    try {
      const double t = compare::Strategy(k, nominal, mv, gains).end_time() + opt.window;
      if (!(t <= longest)) {
        longest = t;
        which = std::string(compare::strategy_name(k)) + " on move " + mv.name;
      }
    } catch (const std::exception&) {
      // That case fails on its own and is reported in its row.
    }
  };
  for (const compare::Case& c : cases) consider(c.strategy, c.move);
  if (trace_move != nullptr)
    for (compare::StrategyKind k : compare::kAllStrategies) consider(k, *trace_move);
  return longest;
}

/// Why the default feedback gains are not finite: the first parameter that, put back to its
/// Table 1 value, makes them finite; "" when none does.
std::string gain_culprit(const Parameters<double>& nominal) {
  const Parameters<double> table1 = Parameters<double>::table1();
  for (const auto& info : kFields) {
    Parameters<double> q = nominal;
    field_ref(q, info.field) = field_value(table1, info.field);
    const compare::Gains g = compare::default_gains(q);
    if (std::isfinite(g.kp) && std::isfinite(g.kd)) return info.name;
  }
  return {};
}

/// An output opened before the work starts (so a bad path fails at once); "-" is stdout.
struct Sink {
  std::unique_ptr<Output> out;
  bool open(std::ostream& stream, const std::string& path, const char* option, std::string& error) {
    out = std::make_unique<Output>(stream);
    return path == "-" || out->open_file(path, option, error);
  }
  bool put(const std::string& text, std::string& error) {
    if (!out->write(text.data(), text.size()) || !out->commit(error)) {
      if (error.empty()) error = "write failed";
      return false;
    }
    return true;
  }
};

int run_compare(const CompareCommand& cmd, std::ostream& out, std::ostream& err) {
  ParameterSet<double> loaded;
  std::string error;
  if (!load_parameters(cmd.source, loaded, error) || !(error = check_parameters(loaded)).empty()) {
    err << "flatarm compare: " << error << "\n";
    return kExitUsage;
  }
  const Parameters<double> nominal = loaded.arm;
  compare::GridOptions g;
  g.quick = cmd.quick;
  for (const std::string& m : cmd.moves) {
    compare::Move mv;
    if (!compare::find_move(m, mv)) {
      err << "flatarm compare: --move: unknown move '" << m << "' (paper, fast, large)\n";
      return kExitUsage;
    }
    g.moves.push_back(m);
  }
  for (const std::string& p : cmd.params) {
    const Field f = field_from_name(p);
    if (f == Field::none) {
      err << "flatarm compare: --param: unknown parameter '" << p << "'\n";
      return kExitUsage;
    }
    g.params.push_back(f);
  }
  for (double l : cmd.levels) {
    if (!(l > -100.0) || !std::isfinite(l)) {
      err << "flatarm compare: --levels: " << l << " is not a percentage above -100\n";
      return kExitUsage;
    }
    g.levels.push_back(l / 100.0);
  }
  compare::Mismatch trace_mm;
  compare::Move trace_mv;
  if (!cmd.traces.empty()) {
    if (!compare::find_move(cmd.trace_move, trace_mv)) {
      err << "flatarm compare: --trace-move: unknown move '" << cmd.trace_move << "'\n";
      return kExitUsage;
    }
    if (!parse_mismatch(cmd.trace_mismatch, trace_mm, error)) {
      err << "flatarm compare: " << error << "\n";
      return kExitUsage;
    }
  }
  if (!(cmd.dt > 0.0) || !(cmd.dt <= 0.01)) {
    err << "flatarm compare: --dt must be in (0, 0.01] s\n";
    return kExitUsage;
  }
  {
    // One file given twice (also as another spelling or through a link) would lose one output.
    const std::string exact = cmd.traces.empty() ? "" : cmd.traces + "-exact.csv";
    const std::string mism = cmd.traces.empty() ? "" : cmd.traces + "-mismatch.csv";
    const std::pair<const char*, const std::string*> outputs[] = {
        {"--csv", &cmd.csv}, {"--markdown", &cmd.markdown}, {"--traces", &exact}, {"--traces", &mism}};
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
        if (same_output_file(*outputs[i].second, *outputs[j].second)) {
          err << "flatarm compare: " << outputs[i].first << " '" << *outputs[i].second << "' and "
              << outputs[j].first << " '" << *outputs[j].second << "' are the same file\n";
          return kExitUsage;
        }
  }

  compare::Gains gains = compare::default_gains(nominal);
  if (cmd.kp) gains.kp = *cmd.kp;
  if (cmd.kd) gains.kd = *cmd.kd;
  if (!std::isfinite(gains.kp) || !std::isfinite(gains.kd)) {
    if ((cmd.kp && !std::isfinite(*cmd.kp)) || (cmd.kd && !std::isfinite(*cmd.kd))) {
      err << "flatarm compare: --kp/--kd must be finite\n";
    } else {
      // The user's gains are fine (or not given): the parameters make pole placement overflow.
      const std::string culprit = gain_culprit(nominal);
      err << "flatarm compare: the default feedback gains (pole placement) are not finite";
      if (!culprit.empty())
        err << " with parameter " << culprit << " = " << field_value(nominal, field_from_name(culprit));
      err << "; give --kp and --kd, or change the parameters\n";
    }
    return kExitUsage;
  }
  compare::RunOptions opt;
  opt.dt = cmd.dt;
  const std::vector<compare::Case> cases = compare::grid(g);
  if (cases.empty()) {
    err << "flatarm compare: no runs selected (check --move, --param, --levels)\n";
    return kExitUsage;
  }
  {
    std::string which;
    const double longest =
        longest_run(cases, cmd.traces.empty() ? nullptr : &trace_mv, nominal, gains, opt, which);
    const double samples = std::floor(longest / cmd.dt) + 1;
    if (!(samples <= kMaxRunSamples)) {
      err << "flatarm compare: --dt " << cmd.dt << " s gives " << samples << " samples in the longest run ("
          << which << ", " << longest << " s, set by the move, its input shaper and the " << opt.window
          << " s residual window); at most " << kMaxRunSamples << " samples a run";
      if (longest / (kMaxRunSamples - 1) <= 0.01)
        err << ": use --dt >= " << longest / (kMaxRunSamples - 1) << " s";
      err << "\n";
      return kExitUsage;
    }
  }

  const bool to_stdout = cmd.csv.empty() && cmd.markdown.empty();
  Sink csv_sink, md_sink, exact_sink, mism_sink;
  if ((!cmd.csv.empty() && !csv_sink.open(out, cmd.csv, "--csv", error)) ||
      (!cmd.markdown.empty() && !md_sink.open(out, cmd.markdown, "--markdown", error)) ||
      (to_stdout && !md_sink.open(out, "-", "--markdown", error)) ||
      (!cmd.traces.empty() && (!exact_sink.open(out, cmd.traces + "-exact.csv", "--traces", error) ||
                               !mism_sink.open(out, cmd.traces + "-mismatch.csv", "--traces", error)))) {
    err << "flatarm compare: " << error << "\n";
    return kExitUsage;
  }

  try {
    const std::vector<compare::Row> rows = compare::run_all(cases, nominal, gains, opt, cmd.threads);
    std::ostringstream csv, md, exact, mism;
    compare::write_csv(csv, rows);
    compare::write_markdown(md, rows);
    if (!cmd.traces.empty()) {
      compare::write_traces(exact, trace_mv, {}, nominal, gains, opt);
      compare::write_traces(mism, trace_mv, trace_mm, nominal, gains, opt);
    }
    if ((csv_sink.out && !csv_sink.put(csv.str(), error)) || (md_sink.out && !md_sink.put(md.str(), error)) ||
        (exact_sink.out && !exact_sink.put(exact.str(), error)) ||
        (mism_sink.out && !mism_sink.put(mism.str(), error))) {
      err << "flatarm compare: " << error << "\n";
      return kExitInternal;  // a resource failure (full disk, file-size limit), not bad input
    }
    std::size_t failed = 0;
    for (const compare::Row& r : rows) failed += r.failure.empty() ? 0 : 1;
    err << "flatarm compare: " << rows.size() << " runs, " << failed << " failed; feedback kp = " << gains.kp
        << " V/rad, kd = " << gains.kd << " V s/rad\n";
    return failed == 0 ? kExitOk : kExitInternal;
  } catch (const std::bad_alloc&) {
    err << "flatarm compare: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    err << "flatarm compare: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace

void add_compare_command(CLI::App& app, Commands& commands) {
  auto cmd = std::make_shared<CompareCommand>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "compare flat, flat+feedback, rigid, rigid+ZV/ZVD feed-forwards on the plant under model mismatch");
  add_param_options(*sub, cmd->source);
  sub->add_option("--csv", cmd->csv, "write every run's metrics as CSV to FILE (- for stdout)")
      ->type_name("FILE");
  sub->add_option("--markdown", cmd->markdown,
                  "write the tables as markdown to FILE (- for stdout; the default when no --csv)")
      ->type_name("FILE");
  sub->add_flag("--quick", cmd->quick, "the paper's move and +-20 % only");
  sub->add_option("--move", cmd->moves, "only this move: paper, fast, large (repeatable)")->type_name("NAME");
  sub->add_option("--param", cmd->params, "perturb only this plant parameter (repeatable)")->type_name("KEY");
  sub->add_option("--levels", cmd->levels, "mismatch levels in percent (default -20,-10,10,20)")
      ->delimiter(',')
      ->type_name("PCT,...");
  sub->add_option("--threads", cmd->threads, "worker threads (default: all cores)")->type_name("N");
  sub->add_option("--dt", cmd->dt, "output step and feedback period [s] (default 0.001)")
      ->type_name("SECONDS");
  sub->add_option("--kp", cmd->kp,
                  "feedback gain on the motor angle [V/rad] (default: pole placement, see docs)")
      ->type_name("V/RAD");
  sub->add_option("--kd", cmd->kd, "feedback gain on the motor rate [V s/rad] (default 0)")
      ->type_name("V*S/RAD");
  sub->add_option("--traces", cmd->traces,
                  "also write y(t) of every strategy to PREFIX-exact.csv and "
                  "PREFIX-mismatch.csv")
      ->type_name("PREFIX");
  sub->add_option("--trace-move", cmd->trace_move, "move of the traces (default paper)")->type_name("NAME");
  sub->add_option("--trace-mismatch", cmd->trace_mismatch,
                  "plant error of the mismatch trace (default Ks=-20)")
      ->type_name("KEY=PCT");
  commands.add(sub, [cmd](std::ostream& out, std::ostream& err) { return run_compare(*cmd, out, err); });
}

}  // namespace flatarm::cli
