#include "plan_options.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <string_view>
#include <type_traits>
#include <utility>

#include "csv.hpp"
#include "number.hpp"
#include "plan_limits.hpp"

namespace flatarm::cli {

namespace {

bool parse_option(const char* option, const std::string& text, double& out, std::string& error) {
  if (parse_finite(text, out)) return true;
  error = std::string(option) + ": '" + text + "' " + number_problem(text);
  return false;
}

/// "Y[,Y1,...,YN]" into a boundary jet; missing derivatives are 0.
bool parse_jet(const char* option, const std::string& text, Generatord::Boundary& out, std::string& error) {
  Generatord::Boundary jet{};
  std::size_t count = 0;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    if (count == jet.size()) {
      error = std::string(option) + ": '" + text + "' has more than " + std::to_string(jet.size()) +
              " values (y and its derivatives up to order " + std::to_string(jet.size() - 1) + ")";
      return false;
    }
    if (!parse_finite(item, jet[count])) {
      error = std::string(option) + ": '" + std::string(item) + "'";
      if (item.size() != text.size()) error += " in '" + text + "'";
      error += " " + number_problem(item);
      return false;
    }
    ++count;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  out = jet;
  return true;
}

bool parse_times(const PlanOptions& o, Plan& plan, std::string& error) {
  if (!parse_option("--t1", o.t1, plan.t1, error)) return false;
  const bool has_t2 = !o.t2.empty(), has_duration = !o.duration.empty();
  if (o.limits.min_time) {
    if (has_t2 || has_duration) {
      error = "--min-time chooses the duration: give neither --t2 nor --duration";
      return false;
    }
  } else if (has_t2 == has_duration) {
    error = has_t2 ? "give either --t2 or --duration, not both" : "give --t2 or --duration";
    return false;
  }
  if (has_t2) {
    if (!parse_option("--t2", o.t2, plan.t2, error)) return false;
    if (!(plan.t2 > plan.t1)) {
      error = "--t2 (" + o.t2 + ") must be greater than --t1 (" + o.t1 + ")";
      return false;
    }
  } else if (has_duration) {
    double duration = 0;
    if (!parse_option("--duration", o.duration, duration, error)) return false;
    if (!(duration > 0)) {
      error = "--duration (" + o.duration + ") must be > 0";
      return false;
    }
    plan.t2 = plan.t1 + duration;
    if (!std::isfinite(plan.t2) || !(plan.t2 > plan.t1)) {
      error = "--duration (" + o.duration + ") is too small or too large for --t1 (" + o.t1 + ")";
      return false;
    }
  }
  if (!parse_option("--rate", o.rate, plan.rate, error)) return false;
  if (!(plan.rate > 0)) {
    error = "--rate (" + o.rate + ") must be > 0";
    return false;
  }
  if (!parse_option("--hold", o.hold, plan.hold, error)) return false;
  if (!(plan.hold >= 0)) {
    error = "--hold (" + o.hold + ") must be >= 0";
    return false;
  }
  return true;
}

/// The model in Scalar (the one validation of the parameters, by the core).
template <class Scalar>
bool make_model(const Parameters<double>& params, Model<Scalar>& md, std::string& error) {
  const Parameters<Scalar> p = params.template cast<Scalar>();
  const Status st = Model<Scalar>::make(p, md);
  if (st.ok()) return true;
  error = explain(st, p);
  if constexpr (std::is_same_v<Scalar, float>) error += " when rounded to float";
  return false;
}

template <class Scalar>
bool plan_generator(const Plan& plan, const Model<Scalar>& md, Generator<Scalar>& gen, std::string& error) {
  typename Generator<Scalar>::Boundary from{}, to{};
  for (std::size_t r = 0; r < from.size(); ++r) {
    from[r] = Scalar(plan.from[r]);
    to[r] = Scalar(plan.to[r]);
  }
  const Status st = gen.plan(md, from, to, Scalar(plan.t1), Scalar(plan.t2));
  if (st.ok()) return true;
  error = std::string("cannot plan the move: ") + describe(st.result);
  if constexpr (std::is_same_v<Scalar, float>) error += " in float";
  return false;
}

}  // namespace

void add_plan_options(CLI::App& app, PlanOptions& o) {
  app.add_option("--from", o.from, "start: y[,y',y'',y''',y''''] in rad, rad/s^k (missing: 0)")
      ->type_name("Y[,Y1,...]")
      ->capture_default_str();
  app.add_option("--to", o.to, "end: y[,y',y'',y''',y''''] (missing derivatives: 0)")
      ->type_name("Y[,Y1,...]")
      ->required();
  app.add_option("--t1", o.t1, "start time [s]")->type_name("SECONDS")->capture_default_str();
  // Empty means "not given" for these two, so an empty value must not get through.
  const CLI::Validator given(
      [](const std::string& s) { return s.empty() ? std::string("the value is empty") : std::string(); }, "");
  app.add_option("--t2", o.t2, "end time [s] (or --duration)")->type_name("SECONDS")->check(given);
  app.add_option("--duration", o.duration, "t2 - t1 [s] (or --t2)")->type_name("SECONDS")->check(given);
  app.add_option("--rate", o.rate, "samples per second [Hz]")->type_name("HZ")->capture_default_str();
  app.add_option("--hold", o.hold, "keep sampling the end state this long after t2 [s]")
      ->type_name("SECONDS")
      ->capture_default_str();
  add_param_options(app, o.params);
  add_limit_options(app, o.limits);
  app.add_option("--scalar", o.scalar, "arithmetic of the generator")
      ->type_name("TYPE")
      ->check(CLI::IsMember({"double", "float"}))
      ->capture_default_str();
}

bool make_grid(double t1, double t_end, double rate, SampleGrid& grid, std::string& error) {
  const double steps = (t_end - t1) * rate;
  // 1e-9 relative: (t2 - t1) rate is an integer up to round-off (1 s * 1000 Hz, 0.3 s * 10 Hz).
  const double last = std::floor(steps + 1e-9 * std::fmax(1.0, steps));
  if (!std::isfinite(steps) || !(last + 1 <= kMaxSamples)) {
    error = "the move would have " + format_number(last + 1) +
            " samples, more than the limit of 1e8: lower --rate or shorten the move";
    return false;
  }
  grid.t1 = t1;
  grid.rate = rate;
  grid.count = static_cast<std::uint64_t>(last) + 1;
  return true;
}

bool resolve_plan(const PlanOptions& o, Plan& plan, std::string& error) {
  Plan p{};
  if (!parse_jet("--from", o.from, p.from, error)) return false;
  if (!parse_jet("--to", o.to, p.to, error)) return false;
  if (!parse_times(o, p, error)) return false;
  if (o.scalar == "double") {
    p.scalar = ScalarType::Double;
  } else if (o.scalar == "float") {
    p.scalar = ScalarType::Float;
  } else {
    error = "--scalar: '" + o.scalar + "' is neither double nor float";
    return false;
  }
  ParameterSet<double> set{};
  if (!load_parameters(o.params, set, error)) return false;
  p.params = set.arm;
  p.amplifier = set.amplifier;
  if (!make_model(p.params, p.model_d, error)) return false;
  if (const Status st = validate(p.amplifier); !st.ok()) {
    error = explain(st, set);
    return false;
  }
  if (p.scalar == ScalarType::Float && !make_model(p.params, p.model_f, error)) return false;
  if (!resolve_limits(o, p, error)) return false;
  if (!make_grid(p.t1, p.t2 + p.hold, p.rate, p.grid, error)) return false;
  if (!plan_generator(p, p.model_d, p.generator_d, error)) return false;
  if (p.scalar == ScalarType::Float && !plan_generator(p, p.model_f, p.generator_f, error)) return false;
  plan = p;
  return true;
}

}  // namespace flatarm::cli
