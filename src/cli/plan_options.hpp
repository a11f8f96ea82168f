#pragma once
/// @file plan_options.hpp
/// The options that define a move (shared by every command that plans one: plan, simulate, ...)
/// and their validation into a ready Generator.
///
/// Two steps, so every message can name the option: add_plan_options() binds the options'
/// text; resolve_plan() parses and checks all of it (numbers finite, t2 > t1, rate > 0, the
/// parameters valid, the output size sane) and plans the generator. Nothing is written by
/// either, so a command can validate everything before it writes anything.

#include <cstdint>
#include <string>
#include <type_traits>

#include "flatarm/generator.hpp"
#include "limit_options.hpp"
#include "params_io.hpp"

namespace CLI {
class App;
}

namespace flatarm::cli {

enum class ScalarType { Double, Float };

/// The plan options as typed on the command line (text; parsed by resolve_plan).
/// Defaults are the documented ones; empty means "not given".
struct PlanOptions {
  std::string from{"0"};         ///< --from Y[,Y1,Y2,Y3,Y4]; missing derivatives are 0
  std::string to;                ///< --to Y[,...] (required)
  std::string t1{"0"};           ///< --t1 [s]
  std::string t2;                ///< --t2 [s], or
  std::string duration;          ///< --duration [s]: exactly one of the two
  std::string rate{"1000"};      ///< --rate [Hz]
  std::string hold{"0"};         ///< --hold [s]: samples continue to t2 + hold
  std::string scalar{"double"};  ///< --scalar double|float
  ParamSource params;            ///< --params FILE, --set KEY=VALUE
  LimitOptions limits;           ///< --min-time, --vmax, ..., --via, --waypoints (limit_options.hpp)
};

/// Binds every plan option to `o`.
void add_plan_options(CLI::App& app, PlanOptions& o);

/// Refuse outputs with more rows than this (1e8 rows of CSV are ~20 GB).
inline constexpr double kMaxSamples = 1e8;

/// Sample times t_k = t1 + k/rate for k = 0..count-1 (computed, never accumulated).
struct SampleGrid {
  double t1{0};
  double rate{1000};
  std::uint64_t count{0};
  double time(std::uint64_t k) const noexcept { return t1 + static_cast<double>(k) / rate; }
};

/// A validated move. The double generator is always planned; the float one only when
/// scalar == Float (its model is then also made in float). The models are made once, by the
/// core (Model::make), and every feed-forward of the plan shares them.
struct Plan {
  Generatord::Boundary from{};
  Generatord::Boundary to{};
  double t1{0};
  double t2{1};
  double rate{1000};
  double hold{0};
  ScalarType scalar{ScalarType::Double};
  Parameters<double> params{};
  Amplifier<double> amplifier{};  ///< vmax, imax: the default voltage limit of --min-time
  Model<double> model_d{};        ///< from params (Model::make)
  Model<float> model_f{};         ///< from params rounded to float (scalar == Float only)
  SampleGrid grid{};              ///< [t1, t2 + hold], both ends included when they fall on the grid
  Generatord generator_d{};
  Generatorf generator_f{};
  PlanSequence sequence{};  ///< via points (replaces the generators when active; see with_feedforward)
  std::string info;         ///< what --min-time/--via chose, for stderr (empty otherwise)

  template <class Scalar>
  const Generator<Scalar>& generator() const noexcept {
    if constexpr (std::is_same_v<Scalar, float>)
      return generator_f;
    else
      return generator_d;
  }
};

/// Calls f(ff) with the plan's feed-forward in Scalar (a FeedForward: the via-point sequence
/// when there is one, else the generator) and returns what f returns. Every command samples
/// a plan through this one path.
template <class Scalar, class F>
auto with_feedforward(const Plan& plan, F&& f) {
  if (plan.sequence.active) {
    if constexpr (std::is_same_v<Scalar, float>)
      return f(plan.sequence.f);
    else
      return f(plan.sequence.d);
  }
  return f(plan.generator<Scalar>());
}

/// The same in the plan's own arithmetic (--scalar).
template <class F>
auto with_plan_feedforward(const Plan& plan, F&& f) {
  if (plan.scalar == ScalarType::Float) return with_feedforward<float>(plan, f);
  return with_feedforward<double>(plan, f);
}

/// Parses and validates `o` into `plan`. Returns false with a message naming the option,
/// parameter field or file line at fault.
bool resolve_plan(const PlanOptions& o, Plan& plan, std::string& error);

/// The grid from t1 to `t_end` at `rate`: count = floor((t_end - t1) rate) + 1, with a
/// relative tolerance so that an end that is on the grid up to round-off is included.
/// Returns false when there would be more than kMaxSamples samples.
bool make_grid(double t1, double t_end, double rate, SampleGrid& grid, std::string& error);

}  // namespace flatarm::cli
