#include "flatarm/sim/sampled.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <string>
#include <utility>

#include "flatarm/sim/input.hpp"

namespace flatarm::sim {

double quantize(double angle, std::uint32_t counts) noexcept {
  if (counts == 0) return angle;
  const double q = 6.283185307179586477 / static_cast<double>(counts);
  return q * std::round(angle / q);
}

namespace {

std::string at_time(double t) {
  std::ostringstream os;
  os.precision(17);
  os << t;
  return os.str();
}

std::string check(const PlantState& x0, double t0, double t_end, const SampledOptions& o) {
  if (!std::isfinite(t0) || !std::isfinite(t_end)) return "t0 and t_end must be finite";
  if (!(t_end > t0)) return "t_end must be greater than t0";
  if (!(o.rate > 0) || !std::isfinite(o.rate)) return "the control rate must be a finite number > 0";
  if ((t_end - t0) * o.rate > 1e8) return "more than 1e8 control periods";
  if (!(o.noise >= 0) || !std::isfinite(o.noise)) return "the noise must be a finite number >= 0";
  if (!std::isfinite(x0.theta) || !std::isfinite(x0.theta_dot) || !std::isfinite(x0.alpha) ||
      !std::isfinite(x0.alpha_dot))
    return "the initial state must be finite";
  const std::vector<double>& ts = o.solver.output_times;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (!std::isfinite(ts[i]) || ts[i] < t0 || ts[i] > t_end)
      return "output time " + at_time(ts[i]) + " is outside [t0, t_end]";
    if (i > 0 && ts[i] < ts[i - 1]) return "output times must be ascending";
  }
  return {};
}

void add(SimStats& total, const SimStats& s) {
  total.steps += s.steps;
  total.rhs_evals += s.rhs_evals;
  total.pieces += s.pieces;
  total.switches += s.switches;
  total.sticks += s.sticks;
  total.slips += s.slips;
}

}  // namespace

Simulation simulate_sampled(const Parameters<double>& plant, const Controller& controller,
                            const PlantState& x0, double t0, double t_end, const SampledOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Simulation out;
  if (!controller) {
    out.error = SimError{ErrorCode::InvalidInput, "no controller"};
    return out;
  }
  if (std::string why = check(x0, t0, t_end, options); !why.empty()) {
    out.error = SimError{ErrorCode::InvalidInput, std::move(why)};
    return out;
  }
  std::vector<double> times = options.solver.output_times;
  if (times.empty()) times = {t0, t_end};
  const double T = 1.0 / options.rate;
  const auto periods = static_cast<std::uint64_t>(std::ceil((t_end - t0) * options.rate - 1e-9));
  Measurement measure(options.counts, options.noise, options.seed);
  PlantState x = x0;
  std::size_t next = 0;
  Options piece = options.solver;
  try {
    for (std::uint64_t k = 0; k < std::max<std::uint64_t>(periods, 1); ++k) {
      const double a = t0 + static_cast<double>(k) * T;
      const double b = k + 1 >= periods ? t_end : std::min(t0 + static_cast<double>(k + 1) * T, t_end);
      Encoders m;
      m.theta = measure(x.theta);
      m.alpha = measure(x.alpha);
      const double v = controller(k, a, m);
      if (!std::isfinite(v)) {
        out.error = SimError{ErrorCode::InputNotFinite,
                             "the controller's voltage is not finite at t = " + at_time(a)};
        break;
      }
      // The piece reports the outputs in [a, b) (b belongs to the next period's voltage), then b.
      piece.output_times.clear();
      while (next < times.size() && (times[next] < b || (b == t_end && times[next] <= b))) {
        piece.output_times.push_back(std::max(times[next], a));
        ++next;
      }
      const bool last_in = !piece.output_times.empty() && piece.output_times.back() == b;
      if (!last_in) piece.output_times.push_back(b);
      const Simulation r = simulate(plant, constant_voltage(v), x, a, b, piece);
      add(out.stats, r.stats);
      const std::size_t keep = last_in ? r.samples.size() : (r.samples.empty() ? 0 : r.samples.size() - 1);
      for (std::size_t i = 0; i < keep && i < r.samples.size(); ++i) out.samples.push_back(r.samples[i]);
      if (!r.ok()) {
        out.error = r.error;
        break;
      }
      x = r.samples.back().x;
      if (b >= t_end) break;
    }
  } catch (const std::exception& e) {
    out.error = SimError{ErrorCode::InputFailed, std::string("the controller threw: ") + e.what()};
  } catch (...) { out.error = SimError{ErrorCode::InputFailed, "the controller threw"}; }
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace flatarm::sim
