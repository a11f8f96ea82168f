#include "flatarm/sim/input.hpp"

#include <cmath>
#include <utility>

namespace flatarm::sim {

Input zero_voltage() { return constant_voltage(0.0); }

Input constant_voltage(double volts) {
  return {InputKind::Voltage, [volts](double) { return volts; }, {}};
}

Input voltage_step(double t_step, double volts) {
  return {InputKind::Voltage, [t_step, volts](double t) { return t < t_step ? 0.0 : volts; }, {t_step}};
}

Input constant_torque(double newton_metres) {
  return {InputKind::Torque, [newton_metres](double) { return newton_metres; }, {}};
}

Input zero_order_hold(Input in, double t0, double period, double t_end) {
  Input out;
  out.kind = in.kind;
  const double n_max = (t_end - t0) / period;
  if (!(period > 0) || !(n_max >= 0) || !std::isfinite(n_max) || n_max > 1e8) {
    out.value = [](double) { return std::nan(""); };  // simulate() then reports the input as not finite
    return out;
  }
  const auto count = static_cast<long>(std::floor(n_max));
  out.breakpoints.reserve(static_cast<std::size_t>(count) + 1);
  for (long k = 0; k <= count; ++k) out.breakpoints.push_back(t0 + static_cast<double>(k) * period);
  out.value = [f = std::move(in.value), t0, period](double t) {
    const double k = std::floor((t - t0) / period);
    return f(k > 0 ? t0 + k * period : t0);
  };
  return out;
}

namespace {
double planned_theta_dot(const Generatord& g, double t) {
  Sample<double> s;
  g.sample(t, s);
  return s.x.theta_dot;
}
int sign(double v) { return (v > 0) - (v < 0); }
}  // namespace

std::vector<double> theta_dot_sign_changes(const Generatord& generator) {
  // A fine grid finds the sign changes; bisection on the computed sign then places each one
  // where the feed-forward's Coulomb term actually switches (to adjacent doubles).
  constexpr int kGrid = 4096;
  const double t1 = generator.polynomial().t1(), t2 = generator.polynomial().t2();
  std::vector<double> out;
  double last_t = t1;
  int last_sign = 0;
  for (int k = 1; k < kGrid; ++k) {
    const double t = t1 + (t2 - t1) * k / kGrid;
    const int s = sign(planned_theta_dot(generator, t));
    if (s == 0) continue;
    if (last_sign != 0 && s != last_sign) {
      double lo = last_t, hi = t;  // sign(lo) == last_sign, sign(hi) != last_sign
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (sign(planned_theta_dot(generator, mid)) == last_sign ? lo : hi) = mid;
      }
      out.push_back(hi);
    }
    last_sign = s;
    last_t = t;
  }
  return out;
}

Input feedforward_input(const Generatord& generator, InputKind kind) {
  Input in;
  in.kind = kind;
  in.value = [generator, kind](double t) {
    Sample<double> s;
    generator.sample(t, s);
    return kind == InputKind::Voltage ? s.x.voltage : s.x.torque;
  };
  in.breakpoints.push_back(generator.polynomial().t1());
  for (double t : theta_dot_sign_changes(generator)) in.breakpoints.push_back(t);
  in.breakpoints.push_back(generator.polynomial().t2());
  return in;
}

}  // namespace flatarm::sim
