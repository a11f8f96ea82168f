#include "strategy.hpp"

#include <stdexcept>

#include "flatarm/sim/input.hpp"
#include "link_mode.hpp"

namespace flatarm::compare {

const char* strategy_name(StrategyKind k) {
  switch (k) {
    case StrategyKind::Flat: return "flat";
    case StrategyKind::FlatFeedback: return "flat+fb";
    case StrategyKind::FlatTracking: return "flat+tracking";
    case StrategyKind::Rigid: return "rigid";
    case StrategyKind::RigidZV: return "rigid+ZV";
    case StrategyKind::RigidZVD: return "rigid+ZVD";
    case StrategyKind::RigidZVDFeedback: return "rigid+ZVD+fb";
  }
  return "?";
}

Gains place_poles(const Parameters<double>& p, double p_slow, double p_fast) {
  const double kt = p.eta_g * p.eta_m * p.Kg * p.Km;  // torque per amp
  const double J = p.Jh + p.JL;
  const double B = p.b + kt * p.Kg * p.Km / p.Rm;
  // J s^2 + (B + kt kd/Rm) s + kt kp/Rm = J (s + p_slow)(s + p_fast)
  return {J * p_slow * p_fast * p.Rm / kt, (J * (p_slow + p_fast) - B) * p.Rm / kt};
}

Gains default_gains(const Parameters<double>& p) {
  // Table 1: B/J = 35.7 1/s already (two thirds of it back-emf); the link mode is 17.7 rad/s.
  // The slow pole at half the link mode keeps the loop's bandwidth well below it, and
  // p_slow + p_fast = B/J makes kd = 0: any rate gain (and any higher kp) clamps the motor
  // harder and takes away the damping that the slipping motor lends the link mode
  // (closed_loop_link_mode: zeta 0.14 open loop, 0.13 here, 0.05 at kp = 30, 0.007 at kp = 100).
  const double kt = p.eta_g * p.eta_m * p.Kg * p.Km;
  const double J = p.Jh + p.JL;
  const double B = p.b + kt * p.Kg * p.Km / p.Rm;
  const double w_link = clamped_link_mode(p, 0.0).omega;
  return place_poles(p, w_link / 2.0, B / J - w_link / 2.0);
}

namespace {
Shaper shaper_for(StrategyKind k, const Parameters<double>& p, double y_target) {
  const Mode m = clamped_link_mode(p, y_target);
  if (k == StrategyKind::RigidZV) return zv(m.f, m.zeta);
  if (k == StrategyKind::RigidZVD || k == StrategyKind::RigidZVDFeedback) return zvd(m.f, m.zeta);
  return unshaped();
}

BoundaryPolynomial<double> polynomial_for(const Move& mv) {
  BoundaryPolynomial<double> poly;
  if (poly.build_rest_to_rest(mv.y1, mv.y2, 0.0, mv.duration) != Result::Ok)
    throw std::invalid_argument("compare: bad move " + mv.name);
  return poly;
}
}  // namespace

Strategy::Strategy(StrategyKind kind, const Parameters<double>& planner, const Move& move, const Gains& gains)
    : kind_(kind),
      move_(move),
      planner_(planner),
      gains_(gains),
      rigid_(polynomial_for(move), shaper_for(kind, planner, move.y2)) {
  const Status s = flat_.plan_rest_to_rest(planner, move.y1, move.y2, 0.0, move.duration);
  if (!s.ok()) throw std::invalid_argument(std::string("compare: plan failed: ") + describe(s.result));
}

double Strategy::feedforward(double t) const {
  if (is_flat()) {
    Sample<double> s;
    flat_.sample(t, s);
    return s.x.voltage;
  }
  return rigid_voltage(planner_, rigid_.at(t));
}

double Strategy::correction(double t, const MotorMeasurement& m) const {
  // flat+tracking keeps state between cycles: compare::simulate() runs its tracker itself.
  if (!uses_measurement() || kind_ == StrategyKind::FlatTracking) return 0.0;
  if (kind_ == StrategyKind::RigidZVDFeedback) {
    const RigidJet r = rigid_.at(t);  // rigid: the planned motor angle is the arm angle
    return gains_.kp * (r.theta - m.theta) + gains_.kd * (r.theta_dot - m.theta_dot);
  }
  Sample<double> s;
  flat_.sample(t, s);
  return gains_.kp * (s.x.theta - m.theta) + gains_.kd * (s.x.theta_dot - m.theta_dot);
}

std::vector<double> Strategy::breakpoints() const {
  if (is_flat()) return sim::feedforward_input(flat_).breakpoints;
  // The shaped reference is a sum of C4 copies of the rest-to-rest polynomial: each copy's
  // start and end, and the sign of theta' (>= 0 for a monotone move: only at the ends).
  std::vector<double> out;
  for (const Impulse& i : rigid_.shaper().impulses) {
    out.push_back(i.t);
    out.push_back(i.t + flat_.polynomial().duration());
  }
  return out;
}

double Strategy::reference(double t) const {
  if (is_flat()) {
    Sample<double> s;
    flat_.sample(t, s);
    return s.y[0];
  }
  return rigid_.at(t).theta;  // rigid: the motor angle is the arm angle
}

double Strategy::end_time() const { return rigid_.end_time(); }

}  // namespace flatarm::compare
