// The C interface over flatarm::Tracker<float> and <double> (flatarm/c/tracker.h). The
// generator block is the one flatarm_c.cpp constructs a flatarm::Generator in (c_blocks.hpp).
#include "flatarm/c/tracker.h"

#include <new>

#include "c_blocks.hpp"
#include "flatarm/generator.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/tracker.hpp"

namespace {

using flatarm::TrackerResult;
using flatarm::capi::CTypes;
using flatarm::capi::generator;

static_assert(FLATARM_TRACKER_OK == int(TrackerResult::Ok) &&
              FLATARM_TRACKER_INVALID_DESIGN == int(TrackerResult::InvalidDesign) &&
              FLATARM_TRACKER_NOT_CONTROLLABLE == int(TrackerResult::NotControllable) &&
              FLATARM_TRACKER_FILTER_DIVERGED == int(TrackerResult::FilterDiverged));

// Unlike the generator, not trivially copyable: Eigen's matrices are not by the letter, so the
// block is only ever written by placement new.
static_assert(flatarm::capi::fits_block<flatarm::Tracker<float>, flatarm_tracker_f>(),
              "flatarm_tracker_f is too small or under-aligned: raise FLATARM_TRACKER_WORDS");
static_assert(flatarm::capi::fits_block<flatarm::Tracker<double>, flatarm_tracker_d>(),
              "flatarm_tracker_d is too small or under-aligned: raise FLATARM_TRACKER_WORDS");

template <class S>
flatarm::Tracker<S>& tracker(typename CTypes<S>::Trk* t) noexcept {
  return flatarm::capi::in_block<flatarm::Tracker<S>>(t);
}

template <class S>
void to_c(const flatarm::TrackerDesign<S>& d, typename CTypes<S>::Design& c) noexcept {
  c.rate = d.rate;
  for (int i = 0; i < 5; ++i) c.poles[i] = d.poles[static_cast<std::size_t>(i)];
  c.counts_per_rev = d.counts_per_rev;
  c.disturbance_noise = d.disturbance_noise;
  c.motor_noise = d.motor_noise;
  c.link_noise = d.link_noise;
  c.vmax = d.vmax;
}
template <class S>
flatarm::TrackerDesign<S> to_cpp(const typename CTypes<S>::Design& c) noexcept {
  flatarm::TrackerDesign<S> d;
  d.rate = c.rate;
  for (int i = 0; i < 5; ++i) d.poles[static_cast<std::size_t>(i)] = c.poles[i];
  d.counts_per_rev = c.counts_per_rev;
  d.disturbance_noise = c.disturbance_noise;
  d.motor_noise = c.motor_noise;
  d.link_noise = c.link_noise;
  d.vmax = c.vmax;
  return d;
}

template <class S>
flatarm_tracker_result init(typename CTypes<S>::Trk* trk, const typename CTypes<S>::Gen* gen,
                            const typename CTypes<S>::Design* design) noexcept {
  if (trk == nullptr || gen == nullptr) return FLATARM_TRACKER_NULL_ARGUMENT;
  const flatarm::Generator<S>& g = generator<S>(gen);
  flatarm::Sample<S> end{};
  g.sample(g.t_end(), end);
  flatarm::Tracker<S> t;
  const TrackerResult r =
      t.configure(g.model(), design ? to_cpp<S>(*design) : flatarm::TrackerDesign<S>{}, end.y[0]);
  if (r == TrackerResult::Ok) ::new (static_cast<void*>(trk->storage_)) flatarm::Tracker<S>(t);
  return static_cast<flatarm_tracker_result>(r);
}

template <class S>
void values_to_c(const flatarm::Sample<S>& s, typename CTypes<S>::Values& v) noexcept {
  v.t = s.t;
  for (int i = 0; i < FLATARM_JET_SIZE; ++i) v.y[i] = s.y[static_cast<std::size_t>(i)];
  v.theta = s.x.theta;
  v.theta_dot = s.x.theta_dot;
  v.alpha = s.x.alpha;
  v.alpha_dot = s.x.alpha_dot;
  v.theta_ddot = s.x.theta_ddot;
  v.alpha_ddot = s.x.alpha_ddot;
  v.torque = s.x.torque;
  v.current = s.x.current;
  v.voltage = s.x.voltage;
  v.phase = static_cast<flatarm_phase>(s.phase);
}

template <class S>
flatarm_phase track(typename CTypes<S>::Trk* trk, const typename CTypes<S>::Gen* gen, S t_k, S theta, S alpha,
                    typename CTypes<S>::Out* out) noexcept {
  if (trk == nullptr || gen == nullptr || out == nullptr) {
    if (out != nullptr) *out = typename CTypes<S>::Out{};
    return FLATARM_PHASE_INVALID_TIME;
  }
  flatarm::TrackerOutput<S> o;
  const flatarm::Phase p = flatarm::track(generator<S>(gen), tracker<S>(trk), t_k, theta, alpha, o);
  out->voltage = o.voltage;
  out->feedforward = o.feedforward;
  out->feedback = o.feedback;
  out->error = o.error;
  out->disturbance = o.disturbance;
  out->saturated = o.saturated ? 1 : 0;
  out->measured = o.measured ? 1 : 0;
  return static_cast<flatarm_phase>(p);
}

template <class S>
flatarm_phase sample_hold(const typename CTypes<S>::Gen* gen, S t_k, S period,
                          typename CTypes<S>::Values* out) noexcept {
  if (gen == nullptr || out == nullptr) return FLATARM_PHASE_INVALID_TIME;
  flatarm::Sample<S> s{};
  flatarm::sample_hold(generator<S>(gen), t_k, period, s);
  values_to_c<S>(s, *out);
  return out->phase;
}

}  // namespace

extern "C" {

const char* flatarm_tracker_result_name(flatarm_tracker_result r) {
  if (r == FLATARM_TRACKER_NULL_ARGUMENT) return "null argument";
  return flatarm::describe(static_cast<TrackerResult>(r));
}

void flatarm_tracker_design_default_f(flatarm_tracker_design_f* d) {
  if (d != nullptr) to_c(flatarm::TrackerDesign<float>{}, *d);
}
flatarm_tracker_result flatarm_tracker_init_f(flatarm_tracker_f* trk, const flatarm_generator_f* gen,
                                              const flatarm_tracker_design_f* design) {
  return init<float>(trk, gen, design);
}
void flatarm_tracker_reset_f(flatarm_tracker_f* trk) {
  if (trk != nullptr) tracker<float>(trk).reset();
}
flatarm_phase flatarm_track_f(flatarm_tracker_f* trk, const flatarm_generator_f* gen, float t_k, float theta,
                              float alpha, flatarm_tracker_output_f* out) {
  return track<float>(trk, gen, t_k, theta, alpha, out);
}
flatarm_phase flatarm_sample_hold_f(const flatarm_generator_f* gen, float t_k, float period,
                                    flatarm_values_f* out) {
  return sample_hold<float>(gen, t_k, period, out);
}

void flatarm_tracker_design_default_d(flatarm_tracker_design_d* d) {
  if (d != nullptr) to_c(flatarm::TrackerDesign<double>{}, *d);
}
flatarm_tracker_result flatarm_tracker_init_d(flatarm_tracker_d* trk, const flatarm_generator_d* gen,
                                              const flatarm_tracker_design_d* design) {
  return init<double>(trk, gen, design);
}
void flatarm_tracker_reset_d(flatarm_tracker_d* trk) {
  if (trk != nullptr) tracker<double>(trk).reset();
}
flatarm_phase flatarm_track_d(flatarm_tracker_d* trk, const flatarm_generator_d* gen, double t_k,
                              double theta, double alpha, flatarm_tracker_output_d* out) {
  return track<double>(trk, gen, t_k, theta, alpha, out);
}
flatarm_phase flatarm_sample_hold_d(const flatarm_generator_d* gen, double t_k, double period,
                                    flatarm_values_d* out) {
  return sample_hold<double>(gen, t_k, period, out);
}

}  // extern "C"
