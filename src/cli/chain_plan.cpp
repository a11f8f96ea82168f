#include "chain_plan.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <cmath>
#include <set>
#include <string_view>
#include <type_traits>
#include <vector>

#include "csv.hpp"
#include "flatarm/chain/generator.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "run.hpp"
#include "urdf_robot.hpp"

namespace flatarm::cli {

namespace {

bool given(const ChainPlanOptions& o, const char* name) {
  const CLI::Option* opt = o.app == nullptr ? nullptr : o.app->get_option_no_throw(name);
  return opt != nullptr && opt->count() > 0;
}

/// Refuses the options that only the single link has (a --params file, limits, via points...).
bool check_options(const ChainPlanOptions& o, std::string& error) {
  static const std::set<std::string> allowed{"--from",  "--to",     "--t1",      "--t2",     "--duration",
                                             "--rate",  "--hold",   "--scalar",  "--output", "--set",
                                             "--robot", "--joints", "--gravity", "--help"};
  if (o.app == nullptr) return true;
  for (const CLI::Option* opt : o.app->get_options()) {
    if (opt->count() == 0) continue;
    const std::string name = opt->get_name();
    if (allowed.count(name) == 0) {
      error = name +
              " does not apply to a chain (--robot); the chain's options are --from, --to, --t1, "
              "--t2, --duration, --rate, --hold, --scalar, --output, --set JOINT.KEY=VALUE, --gravity";
      return false;
    }
  }
  if (o.robot.empty()) {
    error = "--joints and --gravity need --robot FILE.urdf";
    return false;
  }
  if (o.joints.empty()) {
    error = "--robot needs --joints FILE.toml (the elastic and motor constants of every joint)";
    return false;
  }
  return true;
}

/// "Q1,...,QN": exactly n finite numbers.
bool parse_angles(const char* option, const std::string& text, int n, std::vector<double>& out,
                  std::string& error) {
  std::vector<double> v;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    double x = 0;
    if (!parse_finite(item, x)) {
      error = std::string(option) + ": '" + std::string(item) + "' in '" + text + "' is not a finite number";
      return false;
    }
    v.push_back(x);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (static_cast<int>(v.size()) != n) {
    error = std::string(option) + ": '" + text + "' has " + std::to_string(v.size()) +
            " values; the chain has " + std::to_string(n) +
            " joints (one angle per joint, in chain order, rad)";
    return false;
  }
  out = v;
  return true;
}

bool parse_number(const char* option, const std::string& text, double& out, std::string& error) {
  if (parse_finite(text, out)) return true;
  error = std::string(option) + ": '" + text + "' is not a finite number";
  return false;
}

/// The move's times as for the single link: --t1, exactly one of --t2 and --duration, --rate
/// > 0, --hold >= 0.
struct Times {
  double t1{0}, t2{1}, rate{1000}, hold{0};
};

bool parse_times(const PlanOptions& o, Times& t, std::string& error) {
  if (!parse_number("--t1", o.t1, t.t1, error)) return false;
  const bool has_t2 = !o.t2.empty(), has_duration = !o.duration.empty();
  if (has_t2 == has_duration) {
    error = has_t2 ? "give either --t2 or --duration, not both" : "give --t2 or --duration";
    return false;
  }
  if (has_t2) {
    if (!parse_number("--t2", o.t2, t.t2, error)) return false;
    if (!(t.t2 > t.t1)) {
      error = "--t2 (" + o.t2 + ") must be greater than --t1 (" + o.t1 + ")";
      return false;
    }
  } else {
    double duration = 0;
    if (!parse_number("--duration", o.duration, duration, error)) return false;
    if (!(duration > 0)) {
      error = "--duration (" + o.duration + ") must be > 0";
      return false;
    }
    t.t2 = t.t1 + duration;
    if (!std::isfinite(t.t2) || !(t.t2 > t.t1)) {
      error = "--duration (" + o.duration + ") is too small or too large for --t1 (" + o.t1 + ")";
      return false;
    }
  }
  if (!parse_number("--rate", o.rate, t.rate, error)) return false;
  if (!(t.rate > 0)) {
    error = "--rate (" + o.rate + ") must be > 0";
    return false;
  }
  if (!parse_number("--hold", o.hold, t.hold, error)) return false;
  if (!(t.hold >= 0)) {
    error = "--hold (" + o.hold + ") must be >= 0";
    return false;
  }
  return true;
}

std::string header(const urdf::Robot& robot) {
  static constexpr const char* kColumns[] = {"y",         "y_dot", "y_ddot",    "y_d3",   "y_d4",   "theta",
                                             "theta_dot", "alpha", "alpha_dot", "torque", "voltage"};
  std::string h = "t";
  for (const urdf::ChainJoint& j : robot.joints)
    for (const char* c : kColumns) h += "," + j.name + "." + c;
  return h;
}

template <class Scalar, int N>
bool plan_chain(const urdf::Robot& robot, const std::vector<double>& from, const std::vector<double>& to,
                const Times& times, chain::ChainGenerator<Scalar, N>& gen, std::string& error) {
  std::array<Scalar, N> a{}, b{};
  for (int j = 0; j < N; ++j) {
    a[j] = Scalar(from[static_cast<std::size_t>(j)]);
    b[j] = Scalar(to[static_cast<std::size_t>(j)]);
  }
  const Status st = gen.plan_rest_to_rest(chain::cast<Scalar>(urdf::description<N>(robot)), a, b,
                                          Scalar(times.t1), Scalar(times.t2));
  if (st.ok()) return true;
  // check_robot has validated the description, so this is the move (times, boundaries).
  error = std::string("cannot plan the move: ") + describe(st.result);
  if (st.joint >= 0) error += " (joint '" + robot.joints[static_cast<std::size_t>(st.joint)].name + "')";
  if constexpr (std::is_same_v<Scalar, float>) error += " in float";
  return false;
}

template <class Scalar, int N>
bool write_chain(const chain::ChainGenerator<Scalar, N>& gen, const std::string& head, const SampleGrid& grid,
                 Output& sink) {
  return write_rows(sink, head, grid.count, [&](CsvBuffer& csv, std::uint64_t k) {
    chain::ChainSample<Scalar, N> s{};
    gen.sample(static_cast<Scalar>(grid.time(k)), s);
    csv.field(s.t);
    for (int j = 0; j < N; ++j) {
      for (const Scalar v : s.y[j]) csv.field(v);
      const MotionState<Scalar>& x = s.x.joints[j];
      csv.field(x.theta);
      csv.field(x.theta_dot);
      csv.field(x.alpha);
      csv.field(x.alpha_dot);
      csv.field(x.torque);
      csv.field(x.voltage);
    }
    csv.end_row();
  });
}

}  // namespace

void add_chain_plan_options(CLI::App& app, ChainPlanOptions& o) {
  o.app = &app;
  app.add_option("--robot", o.robot,
                 "URDF of a serial chain of revolute joints (then --from/--to: one angle per joint)")
      ->type_name("FILE.urdf")
      ->check(non_empty_path());
  app.add_option("--joints", o.joints,
                 "TOML of the chain's joints: [joints.NAME] Ks, Jh, b, fc, Km, Kg, Rm, ...")
      ->type_name("FILE.toml")
      ->check(non_empty_path());
  app.add_option("--gravity", o.gravity, "gravity in the URDF root frame [m/s^2] (default 0,0,-9.81)")
      ->type_name("X,Y,Z");
}

bool chain_plan_requested(const ChainPlanOptions& o) noexcept {
  return !o.robot.empty() || !o.joints.empty() || given(o, "--gravity");
}

int run_chain_plan(const PlanOptions& plan, const ChainPlanOptions& chain, const std::string& output,
                   std::ostream& out, std::ostream& err) {
  auto fail = [&err](const std::string& message) {
    err << "flatarm plan: " << message << "\n";
    return kExitUsage;
  };
  std::string error;
  if (!check_options(chain, error)) return fail(error);
  urdf::Robot robot;
  if (!urdf::read_urdf_file(chain.robot, robot, error)) return fail(error);
  if (!urdf::load_joints_file(chain.joints, robot, error)) return fail(error);
  for (const std::string& s : plan.params.sets)
    if (!urdf::apply_joint_set(s, robot, error)) return fail(error);
  if (given(chain, "--gravity") && !urdf::parse_gravity(chain.gravity, robot.gravity, error))
    return fail(error);
  for (const urdf::ChainJoint& j : robot.joints)
    if (j.name.find_first_of(",\"\r\n") != std::string::npos)
      return fail("joint '" + j.name + "': a name with a comma, quote or line break cannot name CSV columns");
  const bool as_float = plan.scalar == "float";
  if (plan.scalar != "double" && !as_float)
    return fail("--scalar: '" + plan.scalar + "' is neither double nor float");
  if (std::string bad = urdf::check_robot(robot); !bad.empty()) return fail(bad);
  if (as_float)
    if (std::string bad = urdf::check_robot(robot, true); !bad.empty()) return fail(bad);
  const int n = robot.size();
  std::vector<double> from(static_cast<std::size_t>(n), 0.0), to;
  if (given(chain, "--from") && !parse_angles("--from", plan.from, n, from, error)) return fail(error);
  if (!parse_angles("--to", plan.to, n, to, error)) return fail(error);
  Times times;
  if (!parse_times(plan, times, error)) return fail(error);
  SampleGrid grid;
  if (!make_grid(times.t1, times.t2 + times.hold, times.rate, grid, error)) return fail(error);
  // The single link's cap is on rows of 12 fields; a chain's rows are 1 + 11 N fields wide.
  const double fields = static_cast<double>(grid.count) * (1.0 + 11.0 * n);
  if (fields > kMaxSamples * 12.0)
    return fail("the move would have " + std::to_string(grid.count) + " rows of " +
                std::to_string(1 + 11 * n) +
                " fields, more than the limit of 1.2e9 fields: lower --rate or shorten the move");
  const std::string head = header(robot);
  return urdf::with_joint_count(n, [&](auto count) -> int {
    constexpr int N = decltype(count)::value;
    chain::ChainGenerator<double, N> gen_d;
    chain::ChainGenerator<float, N> gen_f;
    if (!plan_chain(robot, from, to, times, gen_d, error)) return fail(error);
    if (as_float && !plan_chain(robot, from, to, times, gen_f, error)) return fail(error);
    Output sink(out);
    if (!sink.open_file(output, "--output", error)) return fail(error);
    if (as_float)
      write_chain(gen_f, head, grid, sink);
    else
      write_chain(gen_d, head, grid, sink);
    if (!sink.commit(error)) return fail(error);
    return kExitOk;
  });
}

}  // namespace flatarm::cli
