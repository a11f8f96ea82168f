// The excitation. Blocks of full-voltage bangs, +A for T, -A for 2T, +A for T, then a rest at
// 0 V: the voltage jumps excite the link mode and accelerate the motor hard (Jh), the bangs
// make it slide both ways at two speeds, and during the rests the motor sticks while the link
// rings freely (JL, m against Ks). Then four ramps, a jump to +-vmax falling linearly to below
// where the weakest friction holds the motor: the motor slows down through every speed to a
// stop on any plant, which separates b from fc far better than two speeds, whatever the
// plant's friction (fc is what the feed-forward needs most precisely). Each block and each
// pair of ramps is antisymmetric and returns the motor to where it started, so nothing drifts
// on any plant whose friction and gravity are symmetric about hanging down; T and the ramp's
// length are short enough that the fastest plant 30 % off the nominal one still keeps the
// link within +-pi/2.
#include <cmath>
#include <string>
#include <vector>

#include "identify.hpp"

namespace flatarm::identify {

namespace {

/// Motor torque per volt at standstill, G = eta_g eta_m Kg Km / Rm.
double torque_per_volt(const Parameters<double>& p) { return p.eta_g * p.eta_m * p.Kg * p.Km / p.Rm; }

/// Voltage at which Coulomb friction 30 % above the nominal just breaks away.
double breakaway_worst(const Parameters<double>& p) { return 1.3 * p.fc / torque_per_volt(p); }

struct Block {
  double level;  ///< A [V], signed: the first bang's direction
  double half;   ///< T [s]
};

/// A jump to `level` falling linearly to `end` over `length`, then 0 V for `rest`.
struct Ramp {
  double level, end, length, rest;
};

struct Pattern {
  Block blocks[4];
  double rest;
  Ramp ramps[4];
  double period() const {
    double s = 0;
    for (const Block& b : blocks) s += 4 * b.half + rest;
    for (const Ramp& r : ramps) s += r.length + r.rest;
    return s;
  }
};

Pattern pattern(const Parameters<double>& p, double vmax) {
  // The low amplitude close to the breakaway of the plant with fc 30 % high, so that the two
  // speeds differ as much as possible there while every plant still slides.
  const double high = vmax, low = 0.25 * vmax + 0.75 * breakaway_worst(p);
  // T from the steady speed of the fastest plant (fc and b 30 % low): it travels at most
  // 0.45 rad in T.
  const double G = torque_per_volt(p), k = p.Kg * p.Km, fc_low = 0.7 * p.fc, B_low = 0.7 * p.b + G * k;
  auto half = [&](double A) {
    const double w = (G * A - fc_low) / B_low;
    return std::fmin(0.5, std::fmax(0.05, 0.45 / w));
  };
  // The ramp ends at 0.9 of the voltage that holds the fastest plant; on it the speed falls
  // from w0 to 0 while the voltage falls to that hold voltage (quasi-statically, the motor's
  // own time constant is ~7 ms), travelling w0 / 2 times that time: at most 0.6 rad.
  const double hold = fc_low / G, end = 0.9 * hold, w0 = (G * vmax - fc_low) / B_low;
  const double length = 0.6 / (0.5 * w0 * (vmax - hold) / (vmax - end));
  const Ramp up{vmax, end, length, 0.1}, down{-vmax, -end, length, 0.1};
  return {{{high, half(high)}, {-high, half(high)}, {low, half(low)}, {-low, half(low)}},
          0.3,
          {up, down, up, down}};
}

}  // namespace

double experiment_voltage(const Parameters<double>& nominal, double vmax, double t) {
  const Pattern pat = pattern(nominal, vmax);
  double s = std::fmod(std::fmax(t, 0.0), pat.period());
  for (const Block& b : pat.blocks) {
    if (s < b.half) return b.level;
    if (s < 3 * b.half) return -b.level;
    if (s < 4 * b.half) return b.level;
    if (s < 4 * b.half + pat.rest) return 0.0;
    s -= 4 * b.half + pat.rest;
  }
  for (const Ramp& r : pat.ramps) {
    if (s < r.length) return r.level + (r.end - r.level) * s / r.length;
    if (s < r.length + r.rest) return 0.0;
    s -= r.length + r.rest;
  }
  return 0.0;
}

bool design_experiment(const Parameters<double>& nominal, double vmax, double duration, double rate,
                       std::vector<double>& t, std::vector<double>& voltage, std::string& error) {
  if (!(duration > 0) || !std::isfinite(duration) || duration > 3600) {
    error = "--duration must be in (0, 3600] s";
    return false;
  }
  if (!(rate >= 100) || !std::isfinite(rate) || rate > 1e6) {
    error = "--rate must be in [100, 1e6] Hz (the filter needs several samples per 4 ms)";
    return false;
  }
  if (!(vmax > 1.05 * breakaway_worst(nominal))) {
    error = "vmax = " + std::to_string(vmax) +
            " V cannot make the motor slide when fc is 30 % above nominal (needs > " +
            std::to_string(1.05 * breakaway_worst(nominal)) + " V)";
    return false;
  }
  const auto n = static_cast<std::size_t>(std::ceil(duration * rate - 1e-9));
  t.resize(n);
  voltage.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(i) / rate;
    voltage[i] = experiment_voltage(nominal, vmax, t[i]);
  }
  return true;
}

}  // namespace flatarm::identify
