// `flatarm simulate --robot`: the chain's feed-forward on the chain's reference plant, as CSV
// (per joint in chain order, named by the URDF), a summary on stderr.
#include "chain_simulate.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "csv.hpp"
#include "flatarm/chain/generator.hpp"
#include "flatarm/sim/chain.hpp"
#include "flatarm/sim/chain_feedforward.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "run.hpp"
#include "urdf_robot.hpp"

namespace flatarm::cli {

namespace {

constexpr const char* kColumns[] = {"theta", "theta_dot", "alpha", "alpha_dot",
                                    "y",     "voltage",   "y_ref", "error"};

enum class Drive { Flat, Rigid, Zero };

struct ChainSetup {
  urdf::Robot planner;  ///< what the feed-forward is computed for
  urdf::Robot plant;    ///< what is simulated (--plant-joints, --plant-set over the planner's)
  std::vector<double> from, to;
  double t1{0}, t2{1}, rate{1000}, hold{0}, t_end{1};
  bool single{false};  ///< --scalar float: the float generator, sampled and held
  bool zoh{false};
  Drive drive{Drive::Flat};
  std::vector<sim::PlantState> x0;  ///< empty: the plan's state at t1
  sim::Options options{};
};

bool number(const char* option, const std::string& text, double& out, std::string& error) {
  if (parse_finite(text, out)) return true;
  error = std::string(option) + ": '" + text + "' is not a finite number";
  return false;
}

std::string joint_list(const urdf::Robot& r) {
  std::string s;
  for (const auto& j : r.joints) s += (s.empty() ? "" : ",") + j.name;
  return s;
}

/// "A,B,..." with exactly n finite numbers.
bool parse_list(const char* option, const std::string& text, std::size_t n, const char* what,
                std::vector<double>& out, std::string& error) {
  std::vector<double> v;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string item(rest.substr(0, comma));
    double x = 0;
    if (!parse_finite(item, x)) {
      error = std::string(option) + ": '";
      error.append(item).append("' in '").append(text).append("' is not a finite number");
      return false;
    }
    v.push_back(x);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (v.size() != n) {
    error = std::string(option) + ": expected " + std::to_string(n) + " " + what + ", got " +
            std::to_string(v.size());
    return false;
  }
  out = std::move(v);
  return true;
}

/// Messages of the joints reader name --joints and --set; here they are the plant's options.
std::string renamed(std::string error, const std::string& from, const std::string& to) {
  if (error.compare(0, from.size(), from) == 0) error.replace(0, from.size(), to);
  return error;
}

/// "JOINT.mass=VALUE" changes the plant's link mass (inertia scaled with it); other keys are
/// the drive's (the joints reader's rules).
bool apply_plant_set(const std::string& s, urdf::Robot& robot, std::string& error) {
  const auto eq = s.find('='), dot = s.rfind('.', eq);
  if (eq != std::string::npos && dot != std::string::npos && s.compare(dot + 1, eq - dot - 1, "mass") == 0) {
    const int j = robot.find(std::string_view(s).substr(0, dot));
    double m = 0;
    if (j < 0) {
      error = "--plant-set '" + s + "': unknown joint '" + s.substr(0, dot) +
              "' (the chain's joints: " + joint_list(robot) + ")";
      return false;
    }
    if (!parse_finite(std::string_view(s).substr(eq + 1), m) || !(m >= 0)) {
      error = "--plant-set '" + s + "': the mass must be a finite number >= 0";
      return false;
    }
    auto& link = robot.joints[static_cast<std::size_t>(j)].link;
    link.inertia *= link.mass > 0 ? m / link.mass : 0.0;
    link.mass = m;
    return true;
  }
  if (apply_joint_set(s, robot, error)) return true;
  error = renamed(error, "--set", "--plant-set");
  return false;
}

bool resolve(const ChainSimulateOptions& c, const SimulateText& s, ChainSetup& out, std::string& error) {
  const PlanOptions& p = s.plan;
  const LimitOptions& lim = p.limits;
  if (lim.min_time || !lim.vmax.empty() || !lim.tau_max.empty() || !lim.alpha_max.empty() ||
      !lim.imax.empty() || !lim.via.empty() || !lim.waypoints.empty()) {
    error =
        "--robot: limit-aware planning (--min-time, --vmax, --tau-max, --alpha-max, --imax, --via, "
        "--waypoints) is for the single link only";
    return false;
  }
  if (!p.params.file.empty()) {
    error = "--params: a robot's constants come from --joints (and --set JOINT.KEY=VALUE)";
    return false;
  }
  if (!s.plant_params.empty()) {
    error = "--plant-params: a robot's plant constants come from --plant-joints (and --plant-set)";
    return false;
  }
  if (c.robot.empty()) {
    error = std::string(!c.joints.empty()         ? "--joints"
                        : !c.plant_joints.empty() ? "--plant-joints"
                                                  : "--gravity") +
            " needs --robot FILE.urdf";
    return false;
  }
  if (c.joints.empty()) {
    error = "--robot needs --joints FILE.toml (the joints' elastic and motor constants)";
    return false;
  }
  ChainSetup r;
  if (!urdf::read_urdf_file(c.robot, r.planner, error)) return false;
  if (!c.gravity.empty() && !urdf::parse_gravity(c.gravity, r.planner.gravity, error)) return false;
  if (!urdf::load_joints_file(c.joints, r.planner, error)) return false;
  for (const std::string& set : p.params.sets)
    if (!urdf::apply_joint_set(set, r.planner, error)) return false;
  if (std::string why = urdf::check_robot(r.planner, p.scalar == "float"); !why.empty()) {
    error = why;
    return false;
  }
  r.plant = r.planner;
  if (!c.plant_joints.empty() && !urdf::load_joints_file(c.plant_joints, r.plant, error)) {
    error = renamed(error, "--joints", "--plant-joints");
    return false;
  }
  for (const std::string& set : s.plant_sets)
    if (!apply_plant_set(set, r.plant, error)) return false;
  if (std::string why = urdf::check_robot(r.plant); !why.empty()) {
    error = "plant " + why;
    return false;
  }

  const std::size_t n = r.planner.joints.size();
  const std::string names = "values Q1,...,QN, one per joint (" + joint_list(r.planner) + ")";
  if (p.from == "0")
    r.from.assign(n, 0.0);
  else if (!parse_list("--from", p.from, n, names.c_str(), r.from, error))
    return false;
  if (p.to.empty()) {
    error = "--to is required";
    return false;
  }
  if (!parse_list("--to", p.to, n, names.c_str(), r.to, error)) return false;
  if (!number("--t1", p.t1, r.t1, error)) return false;
  if (p.t2.empty() == p.duration.empty()) {
    error = p.t2.empty() ? "give --t2 or --duration" : "give either --t2 or --duration, not both";
    return false;
  }
  if (!p.t2.empty()) {
    if (!number("--t2", p.t2, r.t2, error)) return false;
  } else {
    double d = 0;
    if (!number("--duration", p.duration, d, error)) return false;
    if (!(d > 0)) {
      error = "--duration (" + p.duration + ") must be > 0";
      return false;
    }
    r.t2 = r.t1 + d;
  }
  if (!(r.t2 > r.t1) || !std::isfinite(r.t2)) {
    error = "--t2 must be greater than --t1 (" + p.t1 + ")";
    return false;
  }
  if (!number("--rate", p.rate, r.rate, error)) return false;
  if (!(r.rate > 0)) {
    error = "--rate (" + p.rate + ") must be > 0";
    return false;
  }
  if (!number("--hold", p.hold, r.hold, error)) return false;
  if (!(r.hold >= 0)) {
    error = "--hold (" + p.hold + ") must be >= 0";
    return false;
  }
  if (p.scalar != "double" && p.scalar != "float") {
    error = "--scalar: '" + p.scalar + "' is neither double nor float";
    return false;
  }
  r.single = p.scalar == "float";
  r.zoh = s.zoh || r.single;

  if (s.input == "feedforward")
    r.drive = Drive::Flat;
  else if (s.input == "rigid")
    r.drive = Drive::Rigid;
  else if (s.input == "zero")
    r.drive = Drive::Zero;
  else {
    error = "--input: '" + s.input + "' is not one of feedforward, rigid, zero";
    return false;
  }
  if (!s.x0.empty()) {
    std::vector<double> v;
    if (!parse_list("--x0", s.x0, 4 * n, "numbers THETA,THETA_DOT,ALPHA,ALPHA_DOT per joint", v, error))
      return false;
    for (std::size_t j = 0; j < n; ++j) r.x0.push_back({v[4 * j], v[4 * j + 1], v[4 * j + 2], v[4 * j + 3]});
  }
  r.t_end = r.t2 + r.hold;
  if (!s.t_end.empty() && !number("--t-end", s.t_end, r.t_end, error)) return false;
  if (!(r.t_end > r.t1)) {
    error = "--t-end: must be greater than t1 = " + format_number(r.t1);
    return false;
  }
  if (!s.rtol.empty() && !number("--rtol", s.rtol, r.options.rtol, error)) return false;
  if (!s.atol.empty() && !number("--atol", s.atol, r.options.atol, error)) return false;
  if (!(r.options.rtol > 0) || !(r.options.atol > 0)) {
    error = std::string(!(r.options.rtol > 0) ? "--rtol" : "--atol") + ": must be > 0";
    return false;
  }
  if (s.method != "adams" && s.method != "bdf") {
    error = "--method: '" + s.method + "' is not one of adams, bdf";
    return false;
  }
  r.options.method = s.method == "bdf" ? sim::Method::Bdf : sim::Method::Adams;
  if (!s.tanh_velocity.empty()) {
    if (!number("--tanh-friction", s.tanh_velocity, r.options.tanh_velocity, error)) return false;
    if (!(r.options.tanh_velocity > 0)) {
      error = "--tanh-friction: must be > 0";
      return false;
    }
  }
  SampleGrid grid{};
  if (!make_grid(r.t1, r.t_end, r.rate, grid, error)) return false;
  r.options.output_times.reserve(grid.count);
  for (std::uint64_t k = 0; k < grid.count; ++k)
    r.options.output_times.push_back(std::fmin(grid.time(k), r.t_end));
  out = std::move(r);
  return true;
}

/// `in` sampled at t1 + k/rate and held until the next sample, as firmware outputs it.
sim::ChainInput held(sim::ChainInput in, double t1, double rate, double t_end) {
  const double period = 1.0 / rate;
  in.breakpoints.clear();
  const auto count = static_cast<long>(std::floor((t_end - t1) * rate));
  for (long k = 0; k <= count; ++k) in.breakpoints.push_back(t1 + static_cast<double>(k) * period);
  in.value = [f = std::move(in.value), t1, period](double t, double* out) {
    const double k = std::floor((t - t1) / period);
    f(k > 0 ? t1 + k * period : t1, out);
  };
  return in;
}

std::string short_number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string plan_error(const Status& st, const urdf::Robot& robot) {
  std::string e = std::string("cannot plan the move: ") + describe(st.result);
  if (st.joint >= 0) e += " (joint '" + robot.joints[static_cast<std::size_t>(st.joint)].name + "')";
  return e;
}

template <int N>
int run_n(const ChainSetup& s, const std::string& output, std::ostream& out, std::ostream& err) {
  const char* prefix = "flatarm simulate: ";
  std::array<double, N> q1{};
  std::array<double, N> q2{};
  std::copy_n(s.from.begin(), N, q1.begin());
  std::copy_n(s.to.begin(), N, q2.begin());
  const chain::ChainDescription<double, N> desc = urdf::description<N>(s.planner);
  chain::ChainGenerator<double, N> g;
  if (const Status st = g.plan_rest_to_rest(desc, q1, q2, s.t1, s.t2); !st.ok()) {
    err << prefix << plan_error(st, s.planner) << "\n";
    return kExitUsage;
  }
  sim::ChainInput input;
  if (s.drive == Drive::Zero) {
    input = sim::constant_chain_input(sim::InputKind::Voltage, std::vector<double>(N, 0.0));
  } else if (s.drive == Drive::Rigid) {
    std::vector<BoundaryPolynomial<double>> q(N);
    for (int j = 0; j < N; ++j) q[static_cast<std::size_t>(j)] = g.polynomial().joint(j);
    input = sim::rigid_feedforward_input(sim::chain_plant(desc), q);
  } else {
    input = sim::chain_feedforward_input(g);
    if (s.single) {
      chain::ChainGenerator<float, N> gf;
      std::array<float, N> ff{};
      std::array<float, N> tf{};
      for (int j = 0; j < N; ++j) ff[j] = float(q1[j]), tf[j] = float(q2[j]);
      if (const Status st = gf.plan_rest_to_rest(chain::cast<float>(desc), ff, tf, float(s.t1), float(s.t2));
          !st.ok()) {
        err << prefix << plan_error(st, s.planner) << " in float\n";
        return kExitUsage;
      }
      input.value = [gf](double t, double* v) {
        chain::ChainSample<float, N> f{};
        gf.sample(static_cast<float>(t), f);
        for (int j = 0; j < N; ++j) v[j] = static_cast<double>(f.x.joints[j].voltage);
      };
    }
  }
  if (s.zoh && s.drive != Drive::Zero) input = held(std::move(input), s.t1, s.rate, s.t_end);
  const std::vector<sim::PlantState> x0 = s.x0.empty() ? sim::planned_states(g, s.t1) : s.x0;

  Output sink(out);
  std::string error;
  if (!sink.open_file(output, "--output", error)) {
    err << prefix << error << "\n";
    return kExitUsage;
  }
  const sim::ChainPlant plant = sim::chain_plant(urdf::description<N>(s.plant));
  const sim::ChainSimulation r = sim::simulate_chain(plant, input, x0, s.t1, s.t_end, s.options);
  if (!r.ok()) {
    err << prefix << sim::describe(r.error->code) << ": " << r.error->message << "\n";
    return r.error->code == sim::ErrorCode::InvalidParameter || r.error->code == sim::ErrorCode::InvalidInput
               ? kExitUsage
               : kExitInternal;
  }

  const bool reference = s.drive != Drive::Zero;
  std::vector<double> refs(reference ? r.samples.size() * N : 0);
  std::array<double, N> worst{}, worst_t{};
  worst_t.fill(s.t1);
  chain::ChainSample<double, N> ref{};
  for (std::size_t k = 0; reference && k < r.samples.size(); ++k) {
    g.sample(r.samples[k].t, ref);
    for (int j = 0; j < N; ++j) {
      const sim::PlantState& x = r.samples[k].x[static_cast<std::size_t>(j)];
      refs[k * N + static_cast<std::size_t>(j)] = ref.y[j][0];
      const double e = std::fabs(x.theta + x.alpha - ref.y[j][0]);
      if (e > worst[j]) worst[j] = e, worst_t[j] = r.samples[k].t;
    }
  }
  std::string header = "t";
  for (const auto& j : s.planner.joints)
    for (const char* c : kColumns) header += "," + j.name + "." + c;
  const bool wrote = write_rows(sink, header, r.samples.size(), [&](CsvBuffer& csv, std::uint64_t k) {
    const sim::ChainSample& q = r.samples[k];
    if (!reference) {
      // y_ref and error stay empty without a plan to track: the row as text.
      std::string row = format_number(q.t);
      for (int j = 0; j < N; ++j) {
        const sim::PlantState& x = q.x[static_cast<std::size_t>(j)];
        for (double v : {x.theta, x.theta_dot, x.alpha, x.alpha_dot, x.theta + x.alpha,
                         q.input[static_cast<std::size_t>(j)]})
          row += "," + format_number(v);
        row += ",,";
      }
      csv.line(row);
      return;
    }
    csv.field(q.t);
    for (int j = 0; j < N; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const sim::PlantState& x = q.x[u];
      const double y = x.theta + x.alpha;
      const double yr = refs[k * N + u];
      for (double v : {x.theta, x.theta_dot, x.alpha, x.alpha_dot, y, q.input[u], yr, y - yr}) csv.field(v);
    }
    csv.end_row();
  });
  if (!wrote || !sink.commit(error)) {
    err << prefix << (error.empty() ? std::string("write failed") : error) << "\n";
    return kExitUsage;
  }

  const sim::ChainSample& last = r.samples.back();
  for (int j = 0; j < N; ++j) {
    const auto u = static_cast<std::size_t>(j);
    err << prefix << "joint " << s.planner.joints[u].name << ": ";
    if (reference)
      err << "max |error| = " << short_number(worst[j]) << " rad at t = " << short_number(worst_t[j])
          << " s, ";
    err << r.stats.sticks[u] << " stick, " << r.stats.slips[u] << " slip, motor "
        << sim::describe(last.mode[u]) << " at t = " << short_number(last.t) << " s\n";
  }
  err << prefix << "CVODE " << r.stats.steps << " steps, " << r.stats.rhs_evals << " rhs evaluations, "
      << r.stats.pieces << " (re)starts; stick/slip switches " << r.stats.switches << "; "
      << short_number(r.stats.seconds * 1e3) << " ms over " << r.samples.size() << " samples\n";
  return kExitOk;
}

}  // namespace

void add_chain_simulate_options(CLI::App& app, ChainSimulateOptions& o) {
  app.add_option("--robot", o.robot,
                 "simulate the serial chain of this URDF (with --joints); --from/--to are then Q1,...,QN")
      ->type_name("FILE.urdf")
      ->check(non_empty_path());
  app.add_option("--joints", o.joints, "the chain's elastic and motor constants, [joints.NAME] tables")
      ->type_name("FILE.toml")
      ->check(non_empty_path());
  app.add_option("--plant-joints", o.plant_joints, "the plant's joint constants over the planner's (--robot)")
      ->type_name("FILE.toml")
      ->check(non_empty_path());
  app.add_option("--gravity", o.gravity, "gravity in the URDF's root frame (--robot; default 0,0,-9.81)")
      ->type_name("X,Y,Z");
}

int run_chain_simulate(const ChainSimulateOptions& chain, const SimulateText& s, std::ostream& out,
                       std::ostream& err) {
  ChainSetup setup;
  std::string error;
  if (!resolve(chain, s, setup, error)) {
    err << "flatarm simulate: " << error << "\n";
    return kExitUsage;
  }
  // The run-time joint count to the core's compile-time N (the URDF reader allows 1..7).
  switch (setup.planner.size()) {
    case 1: return run_n<1>(setup, s.output, out, err);
    case 2: return run_n<2>(setup, s.output, out, err);
    case 3: return run_n<3>(setup, s.output, out, err);
    case 4: return run_n<4>(setup, s.output, out, err);
    case 5: return run_n<5>(setup, s.output, out, err);
    case 6: return run_n<6>(setup, s.output, out, err);
    case 7: return run_n<7>(setup, s.output, out, err);
    default:
      err << "flatarm simulate: --robot: " << setup.planner.size() << " joints; at most " << urdf::kMaxJoints
          << " are supported\n";
      return kExitUsage;
  }
}

}  // namespace flatarm::cli
