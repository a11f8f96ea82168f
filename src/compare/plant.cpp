#include "plant.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "flatarm/sim/sampled.hpp"
#include "flatarm/sim/simulate.hpp"
#include "flatarm/tracker.hpp"

namespace flatarm::compare {

namespace {

sim::PlantState rest_at(const Parameters<double>& p, double y) {
  // At rest the link equation reads Ks alpha = m g h sin(y).
  const double alpha = p.m * p.g * p.h * std::sin(y) / p.Ks;
  return {y - alpha, 0.0, alpha, 0.0};
}

void append(Trace& tr, const Strategy& s, double t, const sim::PlantState& x, double V) {
  tr.t.push_back(t);
  tr.y.push_back(x.theta + x.alpha);
  tr.y_ref.push_back(s.reference(t));
  tr.V.push_back(V);
}

[[noreturn]] void fail(const sim::Simulation& r) {
  throw std::runtime_error(std::string(sim::describe(r.error->code)) + ": " + r.error->message);
}

}  // namespace

Trace simulate(const Strategy& s, const Parameters<double>& plant, double y1, double t_end,
               const RunOptions& opt) {
  Trace tr;
  const std::vector<double> times = sim::sample_times(0.0, t_end, 1.0 / opt.dt);
  // sample_times() returns nothing for a grid it refuses (too many samples, bad step): that
  // must not pass for a run without error.
  if (times.size() < 2) throw std::invalid_argument("compare: empty sample grid (time step too small)");
  sim::PlantState x = rest_at(plant, y1);
  // Every strategy starts from rest with the net motor torque exactly at fc and growing (like
  // t for the flat feed-forward, like t^3 for the rigid one): flatarm::sim decides the
  // break-away from the first non-vanishing derivative, so the plant starts exactly at rest.
  sim::Input in{sim::InputKind::Voltage, [&s](double t) { return s.feedforward(t); }, s.breakpoints()};
  if (!s.uses_measurement()) {
    sim::Options o;
    o.output_times = times;
    const sim::Simulation r = sim::simulate(plant, in, x, 0.0, t_end, o);
    if (!r.ok()) fail(r);
    for (const sim::SimSample& k : r.samples) append(tr, s, k.t, k.x, k.input);
    return tr;
  }
  if (s.kind() == StrategyKind::FlatTracking) {
    // The core's tracker once per period from 4096-count encoders, its voltage held.
    const Generator<double>& gen = s.flat();
    Tracker<double> tracker;
    Sample<double> end{};
    gen.sample(gen.t_end(), end);
    TrackerDesign<double> design;
    design.rate = 1.0 / opt.dt;
    if (tracker.configure(gen.model(), design, end.y[0]) != TrackerResult::Ok)
      throw std::runtime_error("compare: tracker design failed");
    sim::SampledOptions so;
    so.rate = 1.0 / opt.dt;
    so.counts = 4096;
    so.solver.output_times = times;
    auto controller = [&](std::uint64_t k, double, const sim::Encoders& m) {
      TrackerOutput<double> out;
      track(gen, tracker, static_cast<double>(k) * opt.dt, m.theta, m.alpha, out);
      return out.voltage;
    };
    const sim::Simulation r = sim::simulate_sampled(plant, controller, x, 0.0, t_end, so);
    if (!r.ok()) fail(r);
    for (const sim::SimSample& k : r.samples) append(tr, s, k.t, k.x, k.input);
    return tr;
  }
  // Sampled feedback: the correction is computed from the state at each output time and held
  // until the next (zero-order hold, as a firmware loop at 1/dt does); the feed-forward runs
  // continuously on top of it.
  const std::vector<double> ff_breaks = in.breakpoints;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t0 = times[k];
    const double u = s.correction(t0, {x.theta, x.theta_dot});
    append(tr, s, t0, x, s.feedforward(t0) + u);
    if (k + 1 >= times.size()) break;
    const double t1 = times[k + 1];
    sim::Input piece{sim::InputKind::Voltage, [&s, u](double t) { return s.feedforward(t) + u; }, {}};
    for (double b : ff_breaks)
      if (b > t0 && b < t1) piece.breakpoints.push_back(b);
    sim::Options o;
    o.output_times = {t1};
    const sim::Simulation r = sim::simulate(plant, piece, x, t0, t1, o);
    if (!r.ok()) fail(r);
    x = r.samples.back().x;
  }
  return tr;
}

}  // namespace flatarm::compare
