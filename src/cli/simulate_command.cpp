// `flatarm simulate`: drives the reference plant (flatarm::sim, CVODE) with a move's
// feed-forward (or 0 V) and writes the plant's trajectory as CSV, a summary on stderr.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "chain_simulate.hpp"
#include "command.hpp"
#include "csv.hpp"
#include "encoder_options.hpp"
#include "flatarm/sim/sampled.hpp"
#include "flatarm/sim/sim.hpp"
#include "flatarm/tracker.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "params_io.hpp"
#include "plan_limits.hpp"
#include "plan_options.hpp"
#include "run.hpp"

namespace flatarm::cli {

namespace {

inline constexpr const char* kSimulateHeader = "t,theta,theta_dot,alpha,alpha_dot,y,voltage,y_ref,error";

struct SimulateCommand {
  PlanOptions plan;
  std::string input{"feedforward"};
  std::string x0;
  std::string t_end;
  ParamSource plant;  ///< --plant-params FILE, --plant-set KEY=VALUE (over the planner's)
  std::string rtol;
  std::string atol;
  std::string method{"adams"};
  std::string tanh_velocity;
  bool zoh{false};
  std::string output;
  ChainSimulateOptions chain;  ///< --robot, --joints, ...: the chain plant (chain_simulate.cpp)
  // --control tracking: the sampled closed loop (tracker.hpp, sim/sampled.hpp).
  std::string control{"feedforward"};
  std::string control_rate;
  std::string encoder_counts;
  std::string noise;
  std::string seed;
  std::string poles;
  std::string disturbance_noise;
  std::string voltage_limit;
};

bool parse_option(const std::string& text, const char* option, double& out, std::string& error) {
  if (parse_finite(text, out)) return true;
  error = std::string(option) + ": '" + text + "' " + number_problem(text);
  return false;
}

bool parse_x0(const std::string& text, sim::PlantState& x, std::string& error) {
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    double value = 0;
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!parse_finite(part, value)) {
      error = "--x0: '" + part + "' " + number_problem(part) + " (expected THETA,THETA_DOT,ALPHA,ALPHA_DOT)";
      return false;
    }
    v.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4) {
    error = "--x0: expected 4 numbers THETA,THETA_DOT,ALPHA,ALPHA_DOT, got " + std::to_string(v.size());
    return false;
  }
  x = {v[0], v[1], v[2], v[3]};
  return true;
}

/// The plant: the planner's parameters, then --plant-params, then each --plant-set.
bool plant_parameters(const SimulateCommand& cmd, const Plan& plan, Parameters<double>& p,
                      std::string& error) {
  ParameterSet<double> set{plan.params, plan.amplifier};
  if (!load_plant_parameters(cmd.plant, set, error)) return false;
  p = set.arm;
  return true;
}

struct Setup {
  Plan plan;
  Parameters<double> plant;
  bool feedforward{true};
  sim::PlantState x0{};
  double t_end{0};
  bool zoh{false};
  SampleGrid grid{};
  sim::Options options{};
  bool tracking{false};
  sim::SampledOptions sampled{};
  TrackerDesign<double> design{};
};

/// The --control tracking options into s; with --control feedforward none of them may be given.
bool resolve_tracking(const SimulateCommand& cmd, Setup& s, std::string& error) {
  if (cmd.control != "feedforward" && cmd.control != "tracking") {
    error = "--control: '" + cmd.control + "' is not one of feedforward, tracking";
    return false;
  }
  s.tracking = cmd.control == "tracking";
  const std::pair<const char*, const std::string*> only[] = {{"--control-rate", &cmd.control_rate},
                                                             {"--encoder-counts", &cmd.encoder_counts},
                                                             {"--noise", &cmd.noise},
                                                             {"--seed", &cmd.seed},
                                                             {"--poles", &cmd.poles},
                                                             {"--disturbance-noise", &cmd.disturbance_noise},
                                                             {"--voltage-limit", &cmd.voltage_limit}};
  if (!s.tracking) {
    for (const auto& [name, value] : only)
      if (!value->empty()) {
        error = std::string(name) + ": only with --control tracking";
        return false;
      }
    return true;
  }
  if (!s.feedforward) {
    error = "--control tracking: needs --input feedforward";
    return false;
  }
  if (s.plan.sequence.active) {
    error = "--control tracking: not available with --via/--waypoints (one move only)";
    return false;
  }
  if (cmd.zoh) {
    error = "--zoh: only with --control feedforward (tracking always holds at --control-rate)";
    return false;
  }
  double rate = 1000;
  if (!cmd.control_rate.empty()) {
    if (!parse_option(cmd.control_rate, "--control-rate", rate, error)) return false;
    if (!(rate > 0) || rate > 1e6) {
      error = "--control-rate: must be > 0 and <= 1e6 Hz";
      return false;
    }
  }
  s.sampled.rate = rate;
  s.design.rate = rate;
  if (!parse_encoder_options(cmd.encoder_counts, cmd.noise, cmd.seed, s.sampled.counts, s.sampled.noise,
                             s.sampled.seed, error))
    return false;
  // The filter assumes the encoders it is given (0: exact angles).
  s.design.counts_per_rev = static_cast<double>(s.sampled.counts);
  if (!cmd.poles.empty()) {
    std::vector<double> v;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = cmd.poles.find(',', start);
      const std::string part =
          cmd.poles.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double p = 0;
      if (!parse_finite(part, p) || !(p > 0)) {
        error = "--poles: '" + part + "' is not a finite number > 0 (rad/s)";
        return false;
      }
      v.push_back(p);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (v.size() != 1 && v.size() != 5) {
      error = "--poles: expected 1 or 5 values, got " + std::to_string(v.size());
      return false;
    }
    for (std::size_t i = 0; i < 5; ++i) s.design.poles[i] = v.size() == 1 ? v[0] : v[i];
  }
  if (!cmd.disturbance_noise.empty()) {
    if (!parse_option(cmd.disturbance_noise, "--disturbance-noise", s.design.disturbance_noise, error))
      return false;
    if (!(s.design.disturbance_noise > 0)) {
      error = "--disturbance-noise: must be > 0";
      return false;
    }
  }
  if (!cmd.voltage_limit.empty()) {
    if (!parse_option(cmd.voltage_limit, "--voltage-limit", s.design.vmax, error)) return false;
    if (!(s.design.vmax > 0)) {
      error = "--voltage-limit: must be > 0";
      return false;
    }
  }
  TrackerGains<double> g;
  const TrackerResult r = design_tracker(Model<double>::from(s.plan.params), s.design, s.plan.to[0], g);
  if (r != TrackerResult::Ok) {
    error = std::string("--control tracking: ") + describe(r);
    return false;
  }
  return true;
}

bool resolve(const SimulateCommand& cmd, Setup& s, std::string& error) {
  if (!resolve_plan(cmd.plan, s.plan, error)) return false;
  if (cmd.input != "feedforward" && cmd.input != "zero") {
    error = "--input: '" + cmd.input + "' is not one of feedforward, zero";
    return false;
  }
  s.feedforward = cmd.input == "feedforward";
  // A float generator evaluated at float(t) is a staircase in t (steps of one float ulp): only
  // its samples at the control rate, held, are meaningful, which is what firmware outputs.
  s.zoh = cmd.zoh || s.plan.scalar == ScalarType::Float;
  if (!plant_parameters(cmd, s.plan, s.plant, error)) return false;
  const double t1 = s.plan.t1;
  if (cmd.x0.empty()) {
    Sample<double> at{};
    s.plan.generator_d.sample(t1, at);
    s.x0 = {at.x.theta, at.x.theta_dot, at.x.alpha, at.x.alpha_dot};
  } else if (!parse_x0(cmd.x0, s.x0, error)) {
    return false;
  }
  s.t_end = s.plan.t2 + s.plan.hold;
  if (!cmd.t_end.empty() && !parse_option(cmd.t_end, "--t-end", s.t_end, error)) return false;
  if (!(s.t_end > t1)) {
    error = "--t-end: must be greater than t1 = " + format_number(t1);
    return false;
  }
  if (!cmd.rtol.empty() && !parse_option(cmd.rtol, "--rtol", s.options.rtol, error)) return false;
  if (!cmd.atol.empty() && !parse_option(cmd.atol, "--atol", s.options.atol, error)) return false;
  if (!(s.options.rtol > 0) || !(s.options.atol > 0)) {
    error = std::string(!(s.options.rtol > 0) ? "--rtol" : "--atol") + ": must be > 0";
    return false;
  }
  if (cmd.method != "adams" && cmd.method != "bdf") {
    error = "--method: '" + cmd.method + "' is not one of adams, bdf";
    return false;
  }
  s.options.method = cmd.method == "bdf" ? sim::Method::Bdf : sim::Method::Adams;
  if (!cmd.tanh_velocity.empty()) {
    if (!parse_option(cmd.tanh_velocity, "--tanh-friction", s.options.tanh_velocity, error)) return false;
    if (!(s.options.tanh_velocity > 0)) {
      error = "--tanh-friction: must be > 0";
      return false;
    }
  }
  if (!resolve_tracking(cmd, s, error)) return false;
  // The output times are s.grid's, streamed (run_simulate): no per-row memory. The sampled
  // tracking loop (sim::simulate_sampled) takes them as a list.
  if (!make_grid(t1, s.t_end, s.plan.rate, s.grid, error)) return false;
  if (s.tracking) {
    s.options.output_times.reserve(s.grid.count);
    for (std::uint64_t k = 0; k < s.grid.count; ++k)
      s.options.output_times.push_back(std::fmin(s.grid.time(k), s.t_end));
  }
  return true;
}

sim::Input make_input(const Setup& s) {
  if (!s.feedforward) return sim::zero_voltage();
  // In the plan's arithmetic: a float plan drives the plant with the firmware's feed-forward.
  sim::Input in = with_plan_feedforward(s.plan, [](const auto& ff) { return sim::feedforward_input(ff); });
  if (s.zoh) return sim::zero_order_hold(std::move(in), s.plan.t1, 1.0 / s.plan.rate, s.t_end);
  return in;
}

/// The sampled closed loop: per period, the hold sample of the plan and the tracker's voltage
/// (in the plan's arithmetic), on the plant with quantized, noisy encoders.
template <class Scalar>
sim::Simulation simulate_tracking(const Setup& s) {
  const Generator<Scalar>& gen = s.plan.generator<Scalar>();
  TrackerDesign<Scalar> d;
  d.rate = Scalar(s.design.rate);
  for (std::size_t i = 0; i < 5; ++i) d.poles[i] = Scalar(s.design.poles[i]);
  d.counts_per_rev = Scalar(s.design.counts_per_rev);
  d.disturbance_noise = Scalar(s.design.disturbance_noise);
  d.motor_noise = Scalar(s.design.motor_noise);
  d.link_noise = Scalar(s.design.link_noise);
  d.vmax = Scalar(s.design.vmax);
  auto tracker = std::make_shared<Tracker<Scalar>>();
  if (tracker->configure(gen.model(), d, Scalar(s.plan.to[0])) != TrackerResult::Ok) {
    sim::Simulation r;
    r.error = sim::SimError{sim::ErrorCode::InvalidInput, "the tracker design failed in this arithmetic"};
    return r;
  }
  const double t1 = s.plan.t1, T = 1.0 / s.sampled.rate;
  auto controller = [&gen, tracker, t1, T](std::uint64_t k, double, const sim::Encoders& m) {
    // t_k from k, not by accumulation: the same times the plant's pieces use.
    const double t_k = t1 + static_cast<double>(k) * T;
    TrackerOutput<Scalar> out;
    track(gen, *tracker, Scalar(t_k), Scalar(m.theta), Scalar(m.alpha), out);
    return static_cast<double>(out.voltage);
  };
  sim::SampledOptions o = s.sampled;
  o.solver = s.options;
  return sim::simulate_sampled(s.plant, controller, s.x0, t1, s.t_end, o);
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

int run_simulate(const SimulateCommand& cmd, std::ostream& out, std::ostream& err) {
  if (cmd.chain.active())
    return run_chain_simulate(cmd.chain,
                              {cmd.plan, cmd.input, cmd.x0, cmd.t_end, cmd.plant.file, cmd.plant.sets,
                               cmd.rtol, cmd.atol, cmd.method, cmd.tanh_velocity, cmd.zoh, cmd.output},
                              out, err);
  Setup s;
  std::string error;
  if (!resolve(cmd, s, error)) {
    err << "flatarm simulate: " << error << "\n";
    return kExitUsage;
  }
  Output sink(out);
  if (!sink.open_file(cmd.output, "--output", error)) {
    err << "flatarm simulate: " << error << "\n";
    return kExitUsage;
  }
  // Rows go out as the simulation produces them (stdout through a spool file, so that a late
  // solver failure still leaves stdout empty): memory does not grow with the row count.
  if (!sink.spool_stdout(error)) {
    err << "flatarm simulate: " << error << "\n";
    return kExitInternal;
  }
  constexpr std::size_t kFlushBytes = std::size_t(1) << 19;
  CsvBuffer csv;
  csv.line(kSimulateHeader);
  double worst = 0, worst_t = s.plan.t1;
  // The hold: the last 0.5 s of the run, or all of it after t2 when the hold is shorter.
  const double hold_from = std::max(s.plan.t2, s.t_end - 0.5);
  double hold_lo = HUGE_VAL, hold_hi = -HUGE_VAL, hold_sum = 0, peak = 0;
  std::uint64_t hold_n = 0;
  auto emit = [&](const sim::SimSample& q) {
    peak = std::max(peak, std::fabs(q.input));
    if (q.t + 1e-12 >= hold_from) {
      const double y = q.x.theta + q.x.alpha;
      hold_lo = std::min(hold_lo, y), hold_hi = std::max(hold_hi, y), hold_sum += y, ++hold_n;
    }
    csv.field(q.t);
    csv.field(q.x.theta);
    csv.field(q.x.theta_dot);
    csv.field(q.x.alpha);
    csv.field(q.x.alpha_dot);
    csv.field(q.x.theta + q.x.alpha);
    csv.field(q.input);
    if (s.feedforward) {
      Sample<double> ref{};
      sample_plan(s.plan, q.t, ref);
      const double e = q.x.theta + q.x.alpha - ref.y[0];
      if (std::fabs(e) > worst) worst = std::fabs(e), worst_t = q.t;
      csv.field(ref.y[0]);
      csv.field(e);
      csv.end_row();
    } else {
      csv.line(",,");
    }
    return csv.size() < kFlushBytes || csv.write_to(sink);  // false: the write failed, stop
  };
  sim::Simulation r;
  if (!s.tracking) {
    sim::SampleStream stream;
    stream.count = s.grid.count;
    stream.time = [&s](std::uint64_t k) { return std::fmin(s.grid.time(k), s.t_end); };
    stream.sink = emit;
    r = sim::simulate(s.plant, make_input(s), s.x0, s.plan.t1, s.t_end, s.options, stream);
  } else {
    // The sampled loop keeps its samples (one per output time); they are written the same way.
    r = s.plan.scalar == ScalarType::Float ? simulate_tracking<float>(s) : simulate_tracking<double>(s);
    r.sample_count = r.samples.size();
    if (!r.samples.empty()) r.last = r.samples.back();
    for (const sim::SimSample& q : r.samples)
      if (!emit(q)) break;  // the write failed: commit() below says why
  }
  if (!r.ok() && r.error->code != sim::ErrorCode::Stopped) {
    if (r.error->code == sim::ErrorCode::OutOfMemory)
      err << "flatarm simulate: out of memory\n";
    else
      err << "flatarm simulate: " << sim::describe(r.error->code) << ": " << r.error->message << "\n";
    return r.error->code == sim::ErrorCode::InvalidParameter || r.error->code == sim::ErrorCode::InvalidInput
               ? kExitUsage
               : kExitInternal;
  }
  const bool wrote = csv.write_to(sink);
  if (!sink.commit(error) || !wrote || !r.last) {  // commit() explains a failed write
    err << "flatarm simulate: " << (error.empty() ? std::string("write failed") : error) << "\n";
    return kExitInternal;  // a resource failure (full disk, file-size limit), not bad input
  }

  const sim::SimSample& last = *r.last;
  err << prefix_lines("flatarm simulate: ", s.plan.info);
  if (s.feedforward)
    err << "flatarm simulate: max |error| = " << number(worst) << " rad at t = " << number(worst_t)
        << " s over " << r.sample_count << " samples\n";
  err << "flatarm simulate: final state at t = " << number(last.t) << " s: theta = " << number(last.x.theta)
      << ", theta_dot = " << number(last.x.theta_dot) << ", alpha = " << number(last.x.alpha)
      << ", alpha_dot = " << number(last.x.alpha_dot) << ", y = " << number(last.x.theta + last.x.alpha)
      << ", motor " << sim::describe(last.mode) << "\n";
  if (s.feedforward && hold_n > 0)
    err << "flatarm simulate: over the last " << number(s.t_end - hold_from) << " s: final offset "
        << number(std::fabs(hold_sum / static_cast<double>(hold_n) - s.plan.to[0])) << " rad, residual "
        << number(0.5 * (hold_hi - hold_lo)) << " rad (half peak-to-peak of y); peak |V| = " << number(peak)
        << " V\n";
  err << "flatarm simulate: CVODE " << r.stats.steps << " steps, " << r.stats.rhs_evals
      << " rhs evaluations, " << r.stats.pieces << " (re)starts; stick/slip switches " << r.stats.switches
      << " (" << r.stats.sticks << " stick, " << r.stats.slips << " slip); " << number(r.stats.seconds * 1e3)
      << " ms\n";
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Commands& commands) {
  auto cmd = std::make_shared<SimulateCommand>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "drive the reference plant (CVODE, stick-slip friction) and write its trajectory as CSV");
  add_plan_options(*sub, cmd->plan);
  sub->add_option("--input", cmd->input, "feedforward (the plan's voltage, default) or zero (0 V)")
      ->type_name("feedforward|zero");
  sub->add_option("--x0", cmd->x0,
                  "initial plant state [rad, rad/s, rad, rad/s]; default: the plan's state at t1")
      ->type_name("THETA,THETA_DOT,ALPHA,ALPHA_DOT");
  sub->add_option("--t-end", cmd->t_end, "end of the simulation [s]; default t2 + hold")
      ->type_name("SECONDS");
  add_plant_options(*sub, cmd->plant);
  sub->add_option("--rtol", cmd->rtol, "CVODE relative tolerance (default 1e-10)")->type_name("X");
  sub->add_option("--atol", cmd->atol, "CVODE absolute tolerance on every state (default 1e-12)")
      ->type_name("X");
  sub->add_option("--method", cmd->method, "CVODE method: adams (default) or bdf")->type_name("adams|bdf");
  sub->add_option("--tanh-friction", cmd->tanh_velocity,
                  "replace stick-slip by the smoothed fc tanh(theta_dot/V) (for comparison)")
      ->type_name("V");
  sub->add_flag(
      "--zoh", cmd->zoh,
      "sample the feed-forward at --rate and hold it (as firmware does; implied by --scalar float)");
  sub->add_option("--control", cmd->control,
                  "feedforward (open loop, default) or tracking (feed-forward + feedback from the encoders)")
      ->type_name("feedforward|tracking");
  sub->add_option("--control-rate", cmd->control_rate, "tracking: control rate [Hz] (default 1000)")
      ->type_name("HZ");
  sub->add_option("--encoder-counts", cmd->encoder_counts,
                  "tracking: counts per revolution of the theta and alpha encoders (default 0 = exact)")
      ->type_name("N");
  sub->add_option("--noise", cmd->noise, "tracking: white noise on each measured angle [rad] (default 0)")
      ->type_name("SIGMA");
  sub->add_option("--seed", cmd->seed, "tracking: seed of the measurement noise (default 0)")->type_name("N");
  sub->add_option("--poles", cmd->poles,
                  "tracking: closed-loop poles of the y error [rad/s], one for all or five (default 25)")
      ->type_name("P[,P2,P3,P4,P5]");
  sub->add_option("--disturbance-noise", cmd->disturbance_noise,
                  "tracking: observer's disturbance random walk [N m/sqrt(s)] (higher: faster)")
      ->type_name("X");
  sub->add_option("--voltage-limit", cmd->voltage_limit, "tracking: amplifier limit vmax [V] (default 15)")
      ->type_name("V");
  sub->add_option("--output,-o", cmd->output, "write to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  add_chain_simulate_options(*sub, cmd->chain);
  commands.add(sub, [cmd](std::ostream& out, std::ostream& err) { return run_simulate(*cmd, out, err); });
}

}  // namespace flatarm::cli
