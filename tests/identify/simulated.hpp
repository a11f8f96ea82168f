#pragma once
// A recording made the way the arm would make it: the excitation held at the sample rate
// drives the CVODE plant, theta and alpha quantized by 4096-count encoders.
#include <cmath>
#include <stdexcept>
#include <string>

#include "flatarm/sim/sim.hpp"
#include "identify.hpp"

namespace flatarm::identify::testing {

inline constexpr double kCount = 2 * 3.14159265358979323846 / 4096;

/// The amplifier's voltage limit the experiments keep to (Table 1's amplifier, UPM-1503).
inline constexpr double kVmax = Amplifier<double>{}.vmax;

inline double quantize(double x, double step) { return step > 0 ? step * std::round(x / step) : x; }

/// The experiment designed for `nominal` applied to `plant`; quantization step `step` (0: none).
inline Recording simulated_recording(const Parameters<double>& nominal, const Parameters<double>& plant,
                                     double duration, double rate = 1000, double step = kCount) {
  Recording r;
  std::string error;
  if (!design_experiment(nominal, kVmax, duration, rate, r.t, r.voltage, error))
    throw std::runtime_error(error);
  sim::Options opt;
  opt.output_times = r.t;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  const sim::Simulation s = sim::simulate(plant, recorded_voltage(r), {}, 0.0, r.t.back(), opt);
  if (!s.ok()) throw std::runtime_error(s.error->message);
  r.theta.resize(r.size());
  r.alpha.resize(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    r.theta[k] = quantize(s.samples[k].x.theta, step);
    r.alpha[k] = quantize(s.samples[k].x.alpha, step);
  }
  return r;
}

/// Nominal with the six estimated parameters scaled by (1 + e_k), kEstimated order.
inline Parameters<double> perturbed(Parameters<double> p, const double (&e)[6]) {
  for (std::size_t k = 0; k < kEstimated.size(); ++k) field_ref(p, kEstimated[k]) *= 1 + e[k];
  return p;
}

}  // namespace flatarm::identify::testing
