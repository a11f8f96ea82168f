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

std::vector<double> theta_dot_sign_changes(const Generatord& generator) {
  std::vector<double> out;
  for_each_sign_change(generator, [&out](double t, int) { out.push_back(t); });
  return out;
}

}  // namespace flatarm::sim
