// The chain plant in CVODE: per joint (theta, theta', alpha, alpha'), the links by Newton-Euler
// (chain_dynamics.cpp), the single-link plant's stick-slip rules at every motor.
#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <exception>
#include <new>
#include <sstream>
#include <string>
#include <utility>

#include "chain_dynamics.hpp"
#include "cvode_session.hpp"
#include "flatarm/sim/chain.hpp"
#include "friction.hpp"

namespace flatarm::sim {

namespace {

constexpr int kPerJoint = 4;

/// Index of state k (theta, theta', alpha, alpha') of joint j in the state vector.
constexpr std::size_t slot(int j, int k) noexcept {
  return static_cast<std::size_t>(j) * kPerJoint + static_cast<std::size_t>(k);
}

/// One motor's constants, as the single-link plant has them.
struct Motor {
  double Jh, Ks, b, fc;
  double k_emf;  ///< Kg Km
  double gain;   ///< eta_g eta_m Kg Km / Rm
  InputKind kind;
  double torque(double u, double theta_dot) const noexcept {
    return kind == InputKind::Voltage ? gain * (u - k_emf * theta_dot) : u;
  }
};

/// |net| within this of fc is "on the edge" of the band (decided by the sign of its change).
double edge_tolerance(double fc) { return 1e-9 * std::max(1.0, fc); }

bool is_slip(FrictionMode m) { return m == FrictionMode::SlipPositive || m == FrictionMode::SlipNegative; }
double slip_sign(FrictionMode m) { return m == FrictionMode::SlipPositive ? 1.0 : -1.0; }

std::string at_time(double t) {
  std::ostringstream os;
  os.precision(17);
  os << t;
  return os.str();
}

/// What the CVODE callbacks see.
struct Context {
  Context(const ChainPlant& p, const ChainInput& in, double tanh_v)
      : plant(p), dyn(p), input(in), n(p.size()), tanh_velocity(tanh_v) {
    const auto size = static_cast<std::size_t>(n);
    for (std::size_t j = 0; j < size; ++j) {
      const chain::JointDrive<double>& d = p.drives[j];
      const double k = d.Kg * d.Km;
      motors.push_back({d.Jh, d.Ks, d.b, d.fc, k, d.eta_g * d.eta_m * k / d.Rm, in.kinds[j]});
    }
    mode.assign(size, FrictionMode::None);
    u.assign(size, 0.0);
    q.assign(size, 0.0);
    qd.assign(size, 0.0);
    qdd.assign(size, 0.0);
    spring.assign(size, 0.0);
  }
  const ChainPlant& plant;
  detail::ChainDynamics dyn;
  const ChainInput& input;
  int n;
  double tanh_velocity;
  std::vector<Motor> motors;
  double a{0}, b{0};  ///< the current piece between breakpoints
  std::vector<FrictionMode> mode;
  std::vector<int> root_joint;  ///< per root function: its joint
  std::vector<double> u, q, qd, qdd, spring;
  bool input_not_finite{false}, singular{false};
  double bad_time{0};
  std::string input_exception;  ///< what the input function threw inside a CVODE callback

  bool stick_slip(int j) const noexcept {
    return motors[static_cast<std::size_t>(j)].fc > 0 && !(tanh_velocity > 0);
  }
  double clamp(double t) const noexcept { return detail::PieceInput{nullptr, a, b}.clamp(t); }

  /// The input at t (one-sided inside the piece) into u; false on a throw or a non-finite value.
  bool inputs_at(double t) {
    const double tc = clamp(t);
    try {
      input.value(tc, u.data());
    } catch (const std::exception& e) {
      input_exception = e.what();
      return false;
    } catch (...) {
      input_exception = "unknown exception";
      return false;
    }
    for (double v : u)
      if (!std::isfinite(v)) {
        input_not_finite = true;
        bad_time = tc;
        return false;
      }
    return true;
  }

  /// q'' of the links at state y; false if M(q) is not positive definite.
  bool link_accelerations(const double* y, double t) {
    for (int j = 0; j < n; ++j) {
      const double* x = y + kPerJoint * j;
      const auto u_ = static_cast<std::size_t>(j);
      q[u_] = x[0] + x[2];
      qd[u_] = x[1] + x[3];
      spring[u_] = motors[u_].Ks * x[2];
    }
    dyn.kinematics(q.data());
    if (dyn.link_accelerations(qd.data(), spring.data(), qdd.data())) return true;
    singular = true;
    bad_time = t;
    return false;
  }

  /// Every motor-side torque but Coulomb friction: tau + Ks alpha - b theta'.
  double net(int j, const double* y) const noexcept {
    const Motor& m = motors[static_cast<std::size_t>(j)];
    const double* x = y + kPerJoint * j;
    return m.torque(u[static_cast<std::size_t>(j)], x[1]) + m.Ks * x[2] - m.b * x[1];
  }

  double coulomb(int j, double theta_dot) const noexcept {
    const Motor& m = motors[static_cast<std::size_t>(j)];
    switch (mode[static_cast<std::size_t>(j)]) {
      case FrictionMode::None: return tanh_velocity > 0 ? m.fc * std::tanh(theta_dot / tanh_velocity) : 0.0;
      case FrictionMode::SlipPositive: return m.fc;
      case FrictionMode::SlipNegative: return -m.fc;
      case FrictionMode::Stuck: return 0.0;  // not used: the motor does not move
    }
    return 0.0;
  }
};

int rhs(realtype t, N_Vector yv, N_Vector ydot, void* data) {
  auto& c = *static_cast<Context*>(data);
  const double* y = N_VGetArrayPointer(yv);
  double* d = N_VGetArrayPointer(ydot);
  if (!c.inputs_at(t)) return -1;
  if (!c.link_accelerations(y, t)) return -1;
  for (int j = 0; j < c.n; ++j) {
    const double* x = y + kPerJoint * j;
    double* dx = d + kPerJoint * j;
    const auto u = static_cast<std::size_t>(j);
    double theta_ddot = 0;
    if (c.mode[u] == FrictionMode::Stuck) {
      dx[0] = 0;
    } else {
      dx[0] = x[1];
      theta_ddot = (c.net(j, y) - c.coulomb(j, x[1])) / c.motors[u].Jh;
    }
    dx[1] = theta_ddot;
    dx[2] = x[3];
    dx[3] = c.qdd[u] - theta_ddot;
  }
  return 0;
}

int roots(realtype t, N_Vector yv, realtype* g, void* data) {
  auto& c = *static_cast<Context*>(data);
  const double* y = N_VGetArrayPointer(yv);
  bool have_input = false;
  for (std::size_t r = 0; r < c.root_joint.size(); ++r) {
    const int j = c.root_joint[r];
    const auto u = static_cast<std::size_t>(j);
    if (c.mode[u] == FrictionMode::Stuck) {
      if (!have_input && !c.inputs_at(t)) return -1;
      have_input = true;
      // The band's edge moved out by decide()'s tolerance: a motor held at the edge (the net
      // torque equal to fc up to round-off, e.g. a feed-forward whose Coulomb term switches on
      // at t1) then starts strictly inside and its break-away is a sign change CVODE sees.
      const double net = c.net(j, y), edge = c.motors[u].fc + edge_tolerance(c.motors[u].fc);
      g[r] = net - edge;      // leaves the band upward
      g[r + 1] = net + edge;  // leaves the band downward
      ++r;
    } else {
      g[r] = y[kPerJoint * j + 1];  // the slipping motor comes to rest
    }
  }
  return 0;
}

/// The driver: pieces between breakpoints, restarts at every mode switch.
class Runner {
 public:
  Runner(const ChainPlant& p, const ChainInput& in, const Options& o, ChainSimulation& out)
      : input_(in), opt_(o), out_(out), ctx_(p, in, o.tanh_velocity), n_(p.size()) {}

  void run(const std::vector<PlantState>& x0, double t0, double t_end);
  long steps() const noexcept { return steps_done_; }
  long rhs_evals() const noexcept { return rhs_done_; }

 private:
  bool fail(ErrorCode code, std::string msg, int flag = 0) {
    out_.error = SimError{code, std::move(msg), flag};
    return false;
  }
  bool cvode_failed(const char* what) {
    if (!ctx_.input_exception.empty())
      return fail(ErrorCode::InputFailed, "the input function threw: " + ctx_.input_exception, cv_.flag());
    if (ctx_.input_not_finite)
      return fail(ErrorCode::InputNotFinite, "the input is not finite at t = " + at_time(ctx_.bad_time),
                  cv_.flag());
    if (ctx_.singular)
      return fail(ErrorCode::SolverFailure,
                  "the mass matrix is not positive definite at t = " + at_time(ctx_.bad_time), cv_.flag());
    if (cv_.flag() == CV_TOO_MUCH_WORK)
      return fail(
          ErrorCode::TooManySteps,
          std::string(what) + ": more than " + std::to_string(opt_.max_steps) + " steps; " + cv_.message(),
          cv_.flag());
    return fail(ErrorCode::SolverFailure, cv_.message(), cv_.flag());
  }
  bool restart(double t);
  void emit_until(double t, bool inclusive);
  bool harvest_counters();
  /// Joint j's mode at the state y_ at t; false if the input or M(q) failed (see cvode_failed).
  bool decide(int j, double t, FrictionMode& out);
  /// Sets joint j's mode, counting sticks and slips; true if it changed.
  bool enter(int j, FrictionMode next) {
    const auto u = static_cast<std::size_t>(j);
    const FrictionMode prev = ctx_.mode[u];
    if (next == prev) return false;
    if (next == FrictionMode::Stuck) ++out_.stats.sticks[u];
    if (is_slip(next)) ++out_.stats.slips[u];  // from rest, or a reversal through zero
    ctx_.mode[u] = next;
    if (next == FrictionMode::Stuck) y_[slot(j, 1)] = 0;
    return true;
  }
  bool count_switch(double t) {
    if (++out_.stats.switches <= opt_.max_switches) return true;
    return fail(ErrorCode::TooManySwitches, "more than " + std::to_string(opt_.max_switches) +
                                                " friction mode switches by t = " + at_time(t));
  }

  const ChainInput& input_;
  const Options& opt_;
  ChainSimulation& out_;
  Context ctx_;
  int n_;
  std::vector<double> y_;  ///< the state at t, kPerJoint per joint
  detail::CvodeSession cv_;
  std::vector<double> times_;
  std::vector<int> found_;
  std::size_t next_out_{0};
  long steps_done_{0}, rhs_done_{0};
  bool started_{false};
};

bool Runner::decide(int j, double t, FrictionMode& out) {
  out = FrictionMode::None;
  if (!ctx_.stick_slip(j)) return true;
  const double* x = y_.data() + kPerJoint * j;
  out = x[1] > 0 ? FrictionMode::SlipPositive : FrictionMode::SlipNegative;
  if (x[1] != 0) return true;

  const Motor& m = ctx_.motors[static_cast<std::size_t>(j)];
  if (!ctx_.inputs_at(t)) return false;
  const double net = ctx_.net(j, y_.data());
  const double margin = std::fabs(net) - m.fc;
  const double tol = edge_tolerance(m.fc);
  auto toward = [](double v) { return v > 0 ? FrictionMode::SlipPositive : FrictionMode::SlipNegative; };
  out = margin > tol ? toward(net) : FrictionMode::Stuck;
  if (std::fabs(margin) > tol) return true;

  // On the edge of the band. As for the single link, the motor breaks away iff the net torque,
  // the motor held, leaves the band at once: the sign of its change D(s) at the smallest s still
  // resolved above rounding, s = H, H/4, H/16, ... down to a few hundred ulps of t, decides
  // (a fixed short look-ahead misses a change that starts like s^3 or flatter). The input's
  // change is taken from the input itself (any order); the link's from alpha' s + alpha'' s^2/2
  // (theta held: alpha'' = q'' of the links, whatever the other motors do). A deflection that
  // leaves the band only at third order or higher is caught by the root functions, whose band
  // edge is moved out by tol.
  const auto u = static_cast<std::size_t>(j);
  const double tau0 = m.torque(ctx_.u[u], 0.0);
  if (!ctx_.link_accelerations(y_.data(), t)) return false;
  const double alpha_ddot = ctx_.qdd[u];
  const double M_jj = ctx_.dyn.mass_matrix()(j, j);
  const double omega = std::sqrt(m.Ks / M_jj + m.Ks / m.Jh);  // the joint's fastest time scale
  const double s_min = 1024 * 8 * DBL_EPSILON * std::max(1.0, std::fabs(t));
  const double H = std::min(0.5 * (ctx_.b - t), 0.25 / omega);
  if (!(H > s_min)) return true;  // no room: stuck, the next piece decides afresh
  const double floor = 1e-13 * (std::fabs(tau0) + std::fabs(m.Ks * x[2]) + m.fc);
  double decisive = 0;
  // A geometric scan of scales. NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
  for (double s = H; s >= s_min; s *= 0.25) {
    if (!ctx_.inputs_at(t + s)) return false;
    const double D = m.torque(ctx_.u[u], 0.0) - tau0 + m.Ks * (x[3] * s + 0.5 * alpha_ddot * s * s);
    if (std::fabs(D) > floor) decisive = D;
  }
  // Unresolved at every scale or pointing inward: static friction holds.
  if (decisive != 0 && decisive * net > 0) out = toward(net);
  return true;
}

void Runner::emit_until(double t, bool inclusive) {
  while (next_out_ < times_.size() && (times_[next_out_] < t || (inclusive && times_[next_out_] == t))) {
    ChainSample s;
    s.t = times_[next_out_++];
    s.x.resize(static_cast<std::size_t>(n_));
    for (int j = 0; j < n_; ++j) {
      const double* x = y_.data() + kPerJoint * j;
      s.x[static_cast<std::size_t>(j)] = {x[0], x[1], x[2], x[3]};
    }
    s.input.assign(static_cast<std::size_t>(n_), 0.0);
    input_.value(s.t, s.input.data());
    s.mode = ctx_.mode;
    out_.samples.push_back(std::move(s));
  }
}

bool Runner::harvest_counters() {
  long nst = 0, nfe = 0;
  if (!cv_.check(CVodeGetNumSteps(cv_.mem(), &nst), "CVodeGetNumSteps"))
    return cvode_failed("CVodeGetNumSteps");
  if (!cv_.check(CVodeGetNumRhsEvals(cv_.mem(), &nfe), "CVodeGetNumRhsEvals"))
    return cvode_failed("CVodeGetNumRhsEvals");
  steps_done_ += nst;
  rhs_done_ += nfe;
  return true;
}

bool Runner::restart(double t) {
  if (started_ && !harvest_counters()) return false;
  const int states = kPerJoint * n_;
  if (!started_) {
    const int method = opt_.method == Method::Bdf ? CV_BDF : CV_ADAMS;
    if (!cv_.create(states, method, rhs, t, y_.data(), &ctx_)) return cvode_failed("CVODE setup");
    void* m = cv_.mem();
    if (!cv_.check(CVodeSStolerances(m, opt_.rtol, opt_.atol), "CVodeSStolerances")) return cvode_failed("");
    if (!cv_.check(CVodeSetMaxStep(m, opt_.max_step), "CVodeSetMaxStep")) return cvode_failed("");
    started_ = true;
  } else {
    std::copy(y_.begin(), y_.end(), cv_.data());
    if (!cv_.check(CVodeReInit(cv_.mem(), t, cv_.y()), "CVodeReInit")) return cvode_failed("");
  }
  ++out_.stats.pieces;
  ctx_.root_joint.clear();
  std::vector<int> dir;
  for (int j = 0; j < n_; ++j) {
    const FrictionMode m = ctx_.mode[static_cast<std::size_t>(j)];
    if (m == FrictionMode::Stuck) {
      ctx_.root_joint.insert(ctx_.root_joint.end(), {j, j});
      dir.insert(dir.end(), {1, -1});  // net - fc rising, net + fc falling
    } else if (is_slip(m)) {
      ctx_.root_joint.push_back(j);
      dir.push_back(m == FrictionMode::SlipPositive ? -1 : 1);  // theta' back through 0
    }
  }
  const int nr = static_cast<int>(dir.size());
  found_.assign(dir.size(), 0);
  void* m = cv_.mem();
  if (!cv_.check(CVodeRootInit(m, nr, nr > 0 ? roots : nullptr), "CVodeRootInit")) return cvode_failed("");
  if (nr > 0 && !cv_.check(CVodeSetRootDirection(m, dir.data()), "CVodeSetRootDirection"))
    return cvode_failed("");
  return cv_.check(CVodeSetStopTime(m, ctx_.b), "CVodeSetStopTime") || cvode_failed("");
}

void Runner::run(const std::vector<PlantState>& x0, double t0, double t_end) {
  times_ = opt_.output_times.empty() ? std::vector<double>{t0, t_end} : opt_.output_times;
  out_.stats.sticks.assign(static_cast<std::size_t>(n_), 0);
  out_.stats.slips.assign(static_cast<std::size_t>(n_), 0);
  y_.resize(slot(n_, 0));
  for (int j = 0; j < n_; ++j) {
    const PlantState& s = x0[static_cast<std::size_t>(j)];
    y_[slot(j, 0)] = s.theta;
    y_[slot(j, 1)] = s.theta_dot;
    y_[slot(j, 2)] = s.alpha;
    y_[slot(j, 3)] = s.alpha_dot;
  }

  std::vector<double> ends;
  for (double b : input_.breakpoints)
    if (b > t0 && b < t_end) ends.push_back(b);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(t_end);

  double t = t0;
  auto decide_all = [&](bool at_start) {
    // At the start every motor is decided; at a breakpoint the input may have jumped: a held
    // motor may break away, one (numerically) at rest is decided afresh, a slipping one keeps on.
    for (int j = 0; j < n_; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const FrictionMode m = ctx_.mode[u];
      double& theta_dot = y_[slot(j, 1)];
      if (!at_start && !(m == FrictionMode::Stuck || (is_slip(m) && theta_dot * slip_sign(m) <= 0))) continue;
      if (!at_start) theta_dot = 0;
      FrictionMode next{};
      if (!decide(j, t, next)) return cvode_failed("");
      if (enter(j, next) && !at_start && !count_switch(t)) return false;
    }
    return true;
  };

  for (std::size_t piece = 0; piece < ends.size(); ++piece) {
    const double b = ends[piece];
    ctx_.a = t;
    ctx_.b = b;
    if (!decide_all(piece == 0)) {
      if (started_) harvest_counters();
      return;
    }
    if (!restart(t)) return;
    emit_until(t, true);  // at t0: after the modes are set
    while (t < b) {
      const double tout = (next_out_ < times_.size() && times_[next_out_] < b) ? times_[next_out_] : b;
      if (tout - t <= 4 * DBL_EPSILON * std::max(1.0, std::fabs(t))) {
        // Too close for CVODE to step to: the state does not change within a few ulps of time.
        t = tout;
        emit_until(t, true);
        continue;
      }
      long nst = 0;
      if (!cv_.check(CVodeGetNumSteps(cv_.mem(), &nst), "CVodeGetNumSteps")) {
        cvode_failed("");
        return;
      }
      const long remaining = opt_.max_steps - steps_done_ - nst;
      if (remaining <= 0) {
        fail(ErrorCode::TooManySteps,
             "more than " + std::to_string(opt_.max_steps) + " CVODE steps by t = " + at_time(t));
        harvest_counters();
        return;
      }
      if (!cv_.check(CVodeSetMaxNumSteps(cv_.mem(), remaining), "CVodeSetMaxNumSteps")) {
        cvode_failed("");
        return;
      }
      realtype tret = t;
      const int flag = CVode(cv_.mem(), tout, cv_.y(), &tret, CV_NORMAL);
      if (!cv_.check(flag, "CVode")) {
        cvode_failed("CVode");
        harvest_counters();
        return;
      }
      std::copy(cv_.data(), cv_.data() + kPerJoint * n_, y_.begin());
      t = tret;
      if (flag == CV_ROOT_RETURN) {
        if (!found_.empty() && !cv_.check(CVodeGetRootInfo(cv_.mem(), found_.data()), "CVodeGetRootInfo")) {
          cvode_failed("");
          return;
        }
      } else {
        std::fill(found_.begin(), found_.end(), 0);
      }
      // Which motors to decide afresh: those whose root fired, and a slip that started at
      // theta' = 0 and drifted the wrong way (no sign change for the root finder to see).
      std::vector<int> redo;
      for (std::size_t r = 0; r < found_.size(); ++r)
        if (found_[r] != 0) redo.push_back(ctx_.root_joint[r]);
      for (int j = 0; j < n_; ++j) {
        const FrictionMode m = ctx_.mode[static_cast<std::size_t>(j)];
        if (is_slip(m) && y_[slot(j, 1)] * slip_sign(m) < 0) redo.push_back(j);
      }
      std::sort(redo.begin(), redo.end());
      redo.erase(std::unique(redo.begin(), redo.end()), redo.end());
      emit_until(t, true);
      if (redo.empty()) continue;
      for (int j : redo) {
        if (is_slip(ctx_.mode[static_cast<std::size_t>(j)])) y_[slot(j, 1)] = 0;
        FrictionMode next{};
        if (!decide(j, t, next)) {
          cvode_failed("");
          harvest_counters();
          return;
        }
        enter(j, next);
        if (!count_switch(t)) {
          harvest_counters();
          return;
        }
      }
      if (b - t <= 4 * DBL_EPSILON * std::max(1.0, std::fabs(t))) {
        t = b;
        break;
      }
      if (!restart(t)) return;
    }
    emit_until(t, true);
  }
  if (started_) harvest_counters();
}

std::string check_run(const ChainPlant& plant, const ChainInput& in, const std::vector<PlantState>& x0,
                      double t0, double t_end, const Options& o) {
  const auto n = static_cast<std::size_t>(plant.size());
  if (!in.value) return "the input has no function";
  if (in.kinds.size() != n)
    return "the input has " + std::to_string(in.kinds.size()) + " kinds for " + std::to_string(n) + " joints";
  if (x0.size() != n)
    return "the initial state has " + std::to_string(x0.size()) + " joints, the plant " + std::to_string(n);
  if (!std::isfinite(t0) || !std::isfinite(t_end)) return "t0 and t_end must be finite";
  if (!(t_end > t0)) return "t_end must be greater than t0";
  for (std::size_t j = 0; j < n; ++j) {
    const PlantState& x = x0[j];
    if (!std::isfinite(x.theta) || !std::isfinite(x.theta_dot) || !std::isfinite(x.alpha) ||
        !std::isfinite(x.alpha_dot))
      return "the initial state of joint " + std::to_string(j) + " must be finite";
  }
  if (!(o.rtol > 0) || !std::isfinite(o.rtol)) return "rtol must be a finite number > 0";
  if (!(o.atol > 0) || !std::isfinite(o.atol)) return "atol must be a finite number > 0";
  if (o.max_steps <= 0) return "max_steps must be > 0";
  if (o.max_switches < 0) return "max_switches must be >= 0";
  if (!(o.max_step >= 0) || !std::isfinite(o.max_step)) return "max_step must be a finite number >= 0";
  if (!(o.tanh_velocity >= 0) || !std::isfinite(o.tanh_velocity))
    return "tanh_velocity must be a finite number >= 0";
  for (double b : in.breakpoints)
    if (!std::isfinite(b)) return "breakpoints must be finite";
  for (std::size_t i = 0; i < o.output_times.size(); ++i) {
    const double t = o.output_times[i];
    if (!std::isfinite(t) || t < t0 || t > t_end)
      return "output time " + at_time(t) + " is outside [t0, t_end]";
    if (i > 0 && t < o.output_times[i - 1]) return "output times must be ascending";
  }
  return {};
}

}  // namespace

ChainSimulation simulate_chain(const ChainPlant& plant, const ChainInput& input,
                               const std::vector<PlantState>& x0, double t0, double t_end,
                               const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  ChainSimulation out;
  if (std::string why = check_chain_plant(plant); !why.empty()) {
    out.error = SimError{ErrorCode::InvalidParameter, "plant " + why};
    return out;
  }
  if (std::string why = check_run(plant, input, x0, t0, t_end, options); !why.empty()) {
    out.error = SimError{ErrorCode::InvalidInput, std::move(why)};
    return out;
  }
  try {
    Runner runner(plant, input, options, out);
    try {
      runner.run(x0, t0, t_end);
    } catch (const std::exception& e) {
      // The input function is user code, also called outside CVODE (output samples).
      out.error = SimError{ErrorCode::InputFailed, std::string("the input function threw: ") + e.what()};
    }
    out.stats.steps = runner.steps();
    out.stats.rhs_evals = runner.rhs_evals();
  } catch (const std::bad_alloc&) { out.error = SimError{ErrorCode::OutOfMemory, "out of memory"}; }
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace flatarm::sim
