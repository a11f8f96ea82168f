#pragma once
// One closed-loop run for the tracking tests: the generator's plan, the tracker per period,
// the CVODE plant with its own parameters, and the measures on the result.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "flatarm/generator.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/sim/sampled.hpp"
#include "flatarm/tracker.hpp"

namespace flatarm::test {

struct TrackMove {
  const char* name;
  double y1, y2, duration;
};
inline const TrackMove kTrackMoves[] = {
    {"paper", 0.0, 0.06, 1.0}, {"fast", 0.0, 0.06, 0.5}, {"large", 0.0, 1.0, 1.0}};

struct TrackSetup {
  std::uint32_t counts{4096};
  double rate{1000};
  double hold{2.0};
  double noise{0};
  bool closed{true};  ///< false: the hold-aware feed-forward alone
  HoldRule rule{HoldRule::Middle};
  TrackerDesign<double> design{};
};

struct TrackResult {
  bool ok{false};
  std::string error;
  double max_move_error{0};  ///< max |y - y*| over [0, duration]
  double max_error{0};       ///< max |y - y*| over the whole run
  double offset{0};          ///< |mean(y) - y2| over the last 0.5 s
  double residual{0};        ///< half peak-to-peak of y over the last 0.5 s
  double peak_voltage{0};    ///< max |V| over the periods
  int moving_late{0};        ///< output samples in the last 0.5 s with the motor not stuck (hunting)
  std::vector<double> t, y, y_ref, v;
};

inline Parameters<double> mismatched(const Parameters<double>& p, Field f, double rel) {
  Parameters<double> q = p;
  if (f != Field::none) field_ref(q, f) *= 1.0 + rel;
  return q;
}

template <class S>
TrackerDesign<S> cast_design(const TrackerDesign<double>& d) {
  TrackerDesign<S> o;
  o.rate = S(d.rate);
  for (std::size_t i = 0; i < 5; ++i) o.poles[i] = S(d.poles[i]);
  o.counts_per_rev = S(d.counts_per_rev), o.disturbance_noise = S(d.disturbance_noise);
  o.motor_noise = S(d.motor_noise), o.link_noise = S(d.link_noise), o.vmax = S(d.vmax);
  o.deadzone = S(d.deadzone), o.settle_deadband = S(d.settle_deadband);
  o.settle_corrections = d.settle_corrections, o.settle_start = S(d.settle_start);
  o.settle_ramp = S(d.settle_ramp), o.settle_loop = S(d.settle_loop);
  o.settle_preload = S(d.settle_preload);
  return o;
}

/// The loop with the controller (generator and tracker) in S; the measures in double.
template <class S = double>
TrackResult run_tracking(const TrackMove& mv, const Parameters<double>& plant, const TrackSetup& su,
                         const Parameters<double>& nominal = Parameters<double>::table1()) {
  TrackResult res;
  Generatord gen;
  Generator<S> gen_s;
  if (!gen.plan_rest_to_rest(nominal, mv.y1, mv.y2, 0.0, mv.duration).ok() ||
      !gen_s.plan_rest_to_rest(nominal.cast<S>(), S(mv.y1), S(mv.y2), S(0), S(mv.duration)).ok()) {
    res.error = "plan failed";
    return res;
  }
  TrackerDesign<double> design = su.design;
  design.rate = su.rate;
  Tracker<S> tracker;
  const TrackerResult tr = tracker.configure(gen_s.model(), cast_design<S>(design), S(mv.y2));
  if (tr != TrackerResult::Ok) {
    res.error = describe(tr);
    return res;
  }
  const double T = 1.0 / su.rate, t_end = mv.duration + su.hold;
  Sample<double> at{};
  gen.sample(0.0, at);
  // The plant at rest where the plan starts, under its own gravity and stiffness.
  const double alpha0 = plant.m * plant.g * plant.h * std::sin(mv.y1) / plant.Ks;
  const sim::PlantState x0{mv.y1 - alpha0, 0.0, alpha0, 0.0};
  sim::SampledOptions so;
  so.rate = su.rate;
  so.counts = su.counts;
  so.noise = su.noise;
  so.seed = 1;
  so.solver.output_times = sim::sample_times(0.0, t_end, su.rate);
  std::vector<double> volts;
  auto controller = [&](std::uint64_t, double t_k, const sim::Encoders& m) {
    double v = 0;
    if (su.closed) {
      TrackerOutput<S> out;
      track(gen_s, tracker, S(t_k), S(m.theta), S(m.alpha), out, su.rule);
      v = double(out.voltage);
    } else {
      Sample<double> s{};
      sample_hold(gen, t_k, T, s, su.rule);
      v = s.x.voltage;
    }
    volts.push_back(v);
    return v;
  };
  const sim::Simulation r = sim::simulate_sampled(plant, controller, x0, 0.0, t_end, so);
  if (!r.ok()) {
    res.error = r.error->message;
    return res;
  }
  double lo = 1e300, hi = -1e300, sum = 0;
  int n = 0;
  for (const sim::SimSample& s : r.samples) {
    Sample<double> ref{};
    gen.sample(s.t, ref);
    const double y = s.x.theta + s.x.alpha, err = std::fabs(y - ref.y[0]);
    res.t.push_back(s.t);
    res.y.push_back(y);
    res.y_ref.push_back(ref.y[0]);
    res.v.push_back(s.input);
    res.max_error = std::max(res.max_error, err);
    if (s.t <= mv.duration) res.max_move_error = std::max(res.max_move_error, err);
    if (s.t >= t_end - 0.5 - 1e-9 && s.mode != sim::FrictionMode::Stuck) ++res.moving_late;
    if (s.t >= t_end - 0.5 - 1e-9) { lo = std::min(lo, y), hi = std::max(hi, y), sum += y, ++n; }
  }
  for (double v : volts) res.peak_voltage = std::max(res.peak_voltage, std::fabs(v));
  res.offset = std::fabs(sum / n - mv.y2);
  res.residual = 0.5 * (hi - lo);
  res.ok = true;
  return res;
}

}  // namespace flatarm::test
