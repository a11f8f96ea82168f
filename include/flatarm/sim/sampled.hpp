#pragma once
/// @file sampled.hpp
/// The sampled-data loop: a digital controller reads the encoders at t_k = t0 + k T, computes a
/// voltage and the amplifier holds it over [t_k, t_k + T) (zero-order hold); the plant between
/// samples is the reference simulation (simulate()). The measurement is quantized to the
/// encoders' counts per revolution and may carry white noise. Not real-time.

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "flatarm/parameters.hpp"
#include "flatarm/sim/options.hpp"
#include "flatarm/sim/simulate.hpp"
#include "flatarm/sim/state.hpp"

namespace flatarm::sim {

/// What the controller reads: the encoders' angles at t_k.
struct Encoders {
  double theta{};  ///< motor angle [rad]
  double alpha{};  ///< joint deflection [rad]
};

/// The controller: the voltage to hold over [t_k, t_k + T) from the measurement at t_k.
/// Called once per period, in order of k.
using Controller = std::function<double(std::uint64_t k, double t_k, const Encoders& measured)>;

struct SampledOptions {
  double rate{1000};        ///< control rate 1/T [Hz]
  std::uint32_t counts{0};  ///< counts per revolution on theta and alpha; 0: exact angles
  double noise{0};          ///< standard deviation of white noise on each angle [rad], before quantization
  std::uint64_t seed{0};    ///< seed of the noise
  Options solver{};         ///< tolerances, limits; output_times: where samples are reported
};

/// An angle as an encoder with `counts` per revolution reports it: the nearest count.
double quantize(double angle, std::uint32_t counts) noexcept;

/// The encoders' reading of an angle: white noise of standard deviation `noise` [rad] (from a
/// generator seeded by `seed`), then quantize(). Each call with noise > 0 draws the next noise
/// value, so a sequence of readings is reproducible from the seed and the call order.
class Measurement {
 public:
  Measurement(std::uint32_t counts, double noise, std::uint64_t seed)
      : counts_(counts), noise_(noise), rng_(seed), normal_(0.0, noise > 0 ? noise : 1.0) {}
  double operator()(double angle) { return quantize(angle + (noise_ > 0 ? normal_(rng_) : 0.0), counts_); }

 private:
  std::uint32_t counts_;
  double noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

/// Runs the loop from x0 at t0 to t_end. Samples are reported at options.solver.output_times
/// (t0 and t_end when empty); SimSample::input is the voltage held at that time. Statistics
/// add up over the periods. Never throws for bad input; returns an error instead (also when
/// the controller throws or returns a non-finite voltage).
Simulation simulate_sampled(const Parameters<double>& plant, const Controller& controller,
                            const PlantState& x0, double t0, double t_end, const SampledOptions& options);

}  // namespace flatarm::sim
