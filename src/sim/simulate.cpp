#include "flatarm/sim/simulate.hpp"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <exception>
#include <new>
#include <sstream>
#include <string>
#include <utility>

#include "cvode_session.hpp"
#include "friction.hpp"
#include "plant.hpp"

namespace flatarm::sim {

const char* describe(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::InvalidParameter: return "invalid plant parameter";
    case ErrorCode::InvalidInput: return "invalid input";
    case ErrorCode::InputNotFinite: return "input not finite";
    case ErrorCode::InputFailed: return "input function failed";
    case ErrorCode::SolverFailure: return "solver failure";
    case ErrorCode::TooManySteps: return "too many steps";
    case ErrorCode::TooManySwitches: return "too many friction mode switches";
    case ErrorCode::OutOfMemory: return "out of memory";
    case ErrorCode::Stopped: return "stopped by the sample sink";
  }
  return "unknown error";
}

namespace {

using detail::PieceInput;
using detail::Plant;

constexpr int kStates = 4;

/// What the CVODE callbacks see.
struct Context {
  Plant plant;
  PieceInput u;
  FrictionMode mode{FrictionMode::None};
  bool input_not_finite{false};
  bool out_of_memory{false};  ///< an allocation failed inside a CVODE callback
  double bad_time{0};
  std::string input_exception;  ///< what the input function threw inside a CVODE callback
};

/// The input at t inside a CVODE callback: exceptions must not cross CVODE's C frames.
bool input_at(Context& c, double t, double& value) {
  try {
    value = c.u(t);
  } catch (const std::bad_alloc&) {
    c.out_of_memory = true;
    return false;
  } catch (const std::exception& e) {
    c.input_exception = e.what();
    return false;
  } catch (...) {
    c.input_exception = "unknown exception";
    return false;
  }
  if (!std::isfinite(value)) {
    c.input_not_finite = true;
    c.bad_time = c.u.clamp(t);
    return false;
  }
  return true;
}

PlantState state_of(const double* y) { return {y[0], y[1], y[2], y[3]}; }

int rhs(realtype t, N_Vector yv, N_Vector ydot, void* data) {
  auto& c = *static_cast<Context*>(data);
  const double* y = N_VGetArrayPointer(yv);
  double* d = N_VGetArrayPointer(ydot);
  const PlantState x = state_of(y);
  double value = 0;
  if (!input_at(c, t, value)) return -1;
  const detail::Accelerations acc = c.plant.accelerations(c.mode, c.plant.torque(value, x.theta_dot), x);
  d[0] = c.mode == FrictionMode::Stuck ? 0.0 : x.theta_dot;
  d[1] = acc.theta_ddot;
  d[2] = x.alpha_dot;
  d[3] = acc.alpha_ddot;
  return 0;
}

int roots(realtype t, N_Vector yv, realtype* g, void* data) {
  auto& c = *static_cast<Context*>(data);
  const PlantState x = state_of(N_VGetArrayPointer(yv));
  if (c.mode == FrictionMode::Stuck) {
    double value = 0;
    if (!input_at(c, t, value)) return -1;
    const double net = c.plant.net(c.plant.torque(value, 0.0), x);
    g[0] = net - c.plant.fc;  // leaves the band upward
    g[1] = net + c.plant.fc;  // leaves the band downward
  } else {
    g[0] = x.theta_dot;  // the slipping motor comes to rest
  }
  return 0;
}

int root_count(FrictionMode m) {
  switch (m) {
    case FrictionMode::None: return 0;
    case FrictionMode::Stuck: return 2;
    default: return 1;
  }
}

bool is_slip(FrictionMode m) { return m == FrictionMode::SlipPositive || m == FrictionMode::SlipNegative; }
double slip_sign(FrictionMode m) { return m == FrictionMode::SlipPositive ? 1.0 : -1.0; }

std::string at_time(double t) {
  std::ostringstream os;
  os.precision(17);
  os << t;
  return os.str();
}

/// The driver: pieces between breakpoints, restarts at every mode switch.
class Runner {
 public:
  Runner(const Parameters<double>& p, const Input& in, const Options& o, const SampleStream* stream,
         Simulation& out)
      : params_(p), input_(in), opt_(o), stream_(stream), out_(out) {}

  void run(const PlantState& x0, double t0, double t_end);
  long steps() const noexcept { return steps_done_; }
  long rhs_evals() const noexcept { return rhs_done_; }

 private:
  bool fail(ErrorCode code, std::string msg, int flag = 0) {
    out_.error = SimError{code, std::move(msg), flag};
    return false;
  }
  bool cvode_failed(const char* what) {
    if (ctx_.out_of_memory)
      return fail(ErrorCode::OutOfMemory, "out of memory in the input function", cv_.flag());
    if (!ctx_.input_exception.empty())
      return fail(ErrorCode::InputFailed, "the input function threw: " + ctx_.input_exception, cv_.flag());
    if (ctx_.input_not_finite)
      return fail(ErrorCode::InputNotFinite, "the input is not finite at t = " + at_time(ctx_.bad_time),
                  cv_.flag());
    if (cv_.flag() == CV_TOO_MUCH_WORK)
      return fail(
          ErrorCode::TooManySteps,
          std::string(what) + ": more than " + std::to_string(opt_.max_steps) + " steps; " + cv_.message(),
          cv_.flag());
    return fail(ErrorCode::SolverFailure, cv_.message(), cv_.flag());
  }
  bool restart(double t, const PlantState& x, FrictionMode mode, double stop);
  /// Reports the output times up to t; false when the sink stopped the run.
  bool emit_until(double t, const PlantState& x, bool inclusive);
  double time_at(std::uint64_t k) const { return timed_by_stream_ ? stream_->time(k) : times_[k]; }
  bool harvest_counters();
  void enter(FrictionMode next) {
    if (next == ctx_.mode) return;
    if (next == FrictionMode::Stuck) ++out_.stats.sticks;
    if (is_slip(next) && !is_slip(ctx_.mode)) ++out_.stats.slips;
    if (is_slip(next) && is_slip(ctx_.mode)) ++out_.stats.slips;  // reversal through zero
    ctx_.mode = next;
  }

  const Parameters<double>& params_;
  const Input& input_;
  const Options& opt_;
  const SampleStream* stream_;  ///< null: keep the samples in out_.samples
  Simulation& out_;
  Context ctx_{};
  detail::CvodeSession cv_;
  std::vector<double> times_;  ///< the output times when not streamed
  std::uint64_t n_times_{0};
  bool timed_by_stream_{false};
  std::uint64_t next_out_{0};
  long steps_done_{0}, rhs_done_{0};
  bool started_{false};
};

bool Runner::emit_until(double t, const PlantState& x, bool inclusive) {
  while (next_out_ < n_times_) {
    const double ts = time_at(next_out_);
    if (!(ts < t || (inclusive && ts == t))) break;
    ++next_out_;
    SimSample s;
    s.t = ts;
    s.x = x;
    s.input = input_.value(ts);
    s.mode = ctx_.mode;
    s.torque = ctx_.plant.torque(s.input, x.theta_dot);
    s.friction = ctx_.plant.coulomb(ctx_.mode, ctx_.plant.net(s.torque, x), x.theta_dot);
    ++out_.sample_count;
    out_.last = s;
    if (stream_ == nullptr) {
      out_.samples.push_back(s);
      continue;
    }
    bool more = false;
    try {
      more = stream_->sink(s);
    } catch (const std::bad_alloc&) {
      throw;  // OutOfMemory, like any other allocation failure
    } catch (const std::exception& e) {
      return fail(ErrorCode::Stopped, std::string("the sample sink threw: ") + e.what());
    }
    if (!more) return fail(ErrorCode::Stopped, "the sample sink stopped the run at t = " + at_time(ts));
  }
  return true;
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

bool Runner::restart(double t, const PlantState& x, FrictionMode mode, double stop) {
  if (started_ && !harvest_counters()) return false;
  enter(mode);
  const double y[kStates] = {x.theta, mode == FrictionMode::Stuck ? 0.0 : x.theta_dot, x.alpha, x.alpha_dot};
  if (started_) std::copy(y, y + kStates, cv_.data());
  if (!started_) {
    const int method = opt_.method == Method::Bdf ? CV_BDF : CV_ADAMS;
    if (!cv_.create(kStates, method, rhs, t, y, &ctx_)) return cvode_failed("CVODE setup");
    void* m = cv_.mem();
    if (!cv_.check(CVodeSStolerances(m, opt_.rtol, opt_.atol), "CVodeSStolerances")) return cvode_failed("");
    if (!cv_.check(CVodeSetMaxStep(m, opt_.max_step), "CVodeSetMaxStep")) return cvode_failed("");
    started_ = true;
  } else if (!cv_.check(CVodeReInit(cv_.mem(), t, cv_.y()), "CVodeReInit")) {
    return cvode_failed("");
  }
  ++out_.stats.pieces;
  void* m = cv_.mem();
  const int n = root_count(mode);
  if (!cv_.check(CVodeRootInit(m, n, n > 0 ? roots : nullptr), "CVodeRootInit")) return cvode_failed("");
  if (n > 0) {
    int dir[2] = {1, -1};  // stuck: net - fc rising, net + fc falling
    if (is_slip(mode)) dir[0] = mode == FrictionMode::SlipPositive ? -1 : 1;  // theta' back through 0
    if (!cv_.check(CVodeSetRootDirection(m, dir), "CVodeSetRootDirection")) return cvode_failed("");
  }
  return cv_.check(CVodeSetStopTime(m, stop), "CVodeSetStopTime") || cvode_failed("");
}

void Runner::run(const PlantState& x0, double t0, double t_end) {
  timed_by_stream_ = stream_ != nullptr && stream_->count > 0;
  if (timed_by_stream_) {
    n_times_ = stream_->count;
  } else {
    times_ = (stream_ != nullptr || opt_.output_times.empty()) ? std::vector<double>{t0, t_end}
                                                               : opt_.output_times;
    n_times_ = times_.size();
  }

  std::vector<double> ends;
  for (double b : input_.breakpoints)
    if (b > t0 && b < t_end) ends.push_back(b);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(t_end);

  ctx_.plant = Plant::from(params_, input_.kind, opt_.tanh_velocity);
  ctx_.u = PieceInput{&input_, t0, ends.front()};
  PlantState x = x0;
  double t = t0;
  FrictionMode mode = detail::decide(ctx_.plant, ctx_.u, t, x);
  ctx_.mode = FrictionMode::None;  // so that enter() counts the first stick or slip
  if (mode == FrictionMode::Stuck) x.theta_dot = 0;

  for (std::size_t piece = 0; piece < ends.size(); ++piece) {
    const double b = ends[piece];
    ctx_.u = PieceInput{&input_, t, b};
    if (piece > 0) {
      // At a breakpoint the input may have jumped: a held motor may break away, a motor
      // that is (numerically) at rest is decided afresh; a slipping one keeps slipping.
      if (mode == FrictionMode::Stuck || (is_slip(mode) && x.theta_dot * slip_sign(mode) <= 0)) {
        x.theta_dot = 0;
        mode = detail::decide(ctx_.plant, ctx_.u, t, x);
        if (mode != ctx_.mode && ++out_.stats.switches > opt_.max_switches) {
          fail(ErrorCode::TooManySwitches, "more than " + std::to_string(opt_.max_switches) +
                                               " friction mode switches by t = " + at_time(t));
          return;
        }
      }
    }
    if (!restart(t, x, mode, b)) return;
    if (!emit_until(t, x, true)) return;  // at t0: after restart() has set the mode
    while (t < b) {
      const double next = next_out_ < n_times_ ? time_at(next_out_) : b;
      const double tout = next < b ? next : b;
      if (tout - t <= 4 * DBL_EPSILON * std::max(1.0, std::fabs(t))) {
        // Too close for CVODE to step to: the state does not change within a few ulps of time.
        t = tout;
        if (!emit_until(t, x, true)) return;
        continue;
      }
      long remaining = opt_.max_steps - steps_done_;
      long nst = 0;
      if (!cv_.check(CVodeGetNumSteps(cv_.mem(), &nst), "CVodeGetNumSteps")) {
        cvode_failed("");
        return;
      }
      remaining -= nst;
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
      x = state_of(cv_.data());
      t = tret;
      bool switch_now = flag == CV_ROOT_RETURN;
      // A slip that started at theta' = 0 and drifted the wrong way has no sign change for
      // the root finder to see: treat it as the motor coming to rest.
      if (!switch_now && is_slip(mode) && x.theta_dot * slip_sign(mode) < 0) switch_now = true;
      if (!emit_until(t, x, true)) {
        harvest_counters();
        return;
      }
      if (!switch_now) continue;
      if (is_slip(mode)) x.theta_dot = 0;  // the root: the motor is at rest
      mode = detail::decide(ctx_.plant, ctx_.u, t, x);
      if (++out_.stats.switches > opt_.max_switches) {
        fail(ErrorCode::TooManySwitches, "more than " + std::to_string(opt_.max_switches) +
                                             " friction mode switches by t = " + at_time(t));
        harvest_counters();
        return;
      }
      if (b - t <= 4 * DBL_EPSILON * std::max(1.0, std::fabs(t))) {
        t = b;
        break;
      }
      if (!restart(t, x, mode, b)) return;
    }
    if (!emit_until(t, x, true)) break;
  }
  if (started_) harvest_counters();
}

std::string check_inputs(const Input& in, const PlantState& x0, double t0, double t_end, const Options& o) {
  if (!in.value) return "the input has no function";
  if (!std::isfinite(t0) || !std::isfinite(t_end)) return "t0 and t_end must be finite";
  if (!(t_end > t0)) return "t_end must be greater than t0";
  if (!std::isfinite(x0.theta) || !std::isfinite(x0.theta_dot) || !std::isfinite(x0.alpha) ||
      !std::isfinite(x0.alpha_dot))
    return "the initial state must be finite";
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

std::string check_stream(const SampleStream& s, double t0, double t_end) {
  if (!s.sink) return "the sample stream has no sink";
  if (s.count > 0 && !s.time) return "the sample stream has no time function";
  double previous = t0;
  for (std::uint64_t k = 0; k < s.count; ++k) {
    const double t = s.time(k);
    if (!std::isfinite(t) || t < t0 || t > t_end)
      return "output time " + at_time(t) + " is outside [t0, t_end]";
    if (t < previous) return "output times must be ascending";
    previous = t;
  }
  return {};
}

Simulation run_simulation(const Parameters<double>& plant, const Input& input, const PlantState& x0,
                          double t0, double t_end, const Options& options, const SampleStream* stream) {
  const auto start = std::chrono::steady_clock::now();
  Simulation out;
  const Status check = validate(plant);
  if (!check.ok()) {
    out.error = SimError{
        ErrorCode::InvalidParameter,
        std::string("plant parameter ") + field_name(check.field) + " " + describe(check.result), 0, check};
    return out;
  }
  std::string why = check_inputs(input, x0, t0, t_end, options);
  if (why.empty() && stream != nullptr) why = check_stream(*stream, t0, t_end);
  if (!why.empty()) {
    out.error = SimError{ErrorCode::InvalidInput, std::move(why)};
    return out;
  }
  try {
    Runner runner(plant, input, options, stream, out);
    try {
      runner.run(x0, t0, t_end);
    } catch (const std::bad_alloc&) {
      throw;  // reported below as what it is, not as the input's failure
    } catch (const std::exception& e) {
      // The input function is user code, also called outside CVODE (mode decisions, samples).
      out.error = SimError{ErrorCode::InputFailed, std::string("the input function threw: ") + e.what()};
    }
    out.stats.steps = runner.steps();
    out.stats.rhs_evals = runner.rhs_evals();
  } catch (const std::bad_alloc&) { out.error = SimError{ErrorCode::OutOfMemory, "out of memory"}; }
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

Simulation simulate(const Parameters<double>& plant, const Input& input, const PlantState& x0, double t0,
                    double t_end, const Options& options) {
  return run_simulation(plant, input, x0, t0, t_end, options, nullptr);
}

Simulation simulate(const Parameters<double>& plant, const Input& input, const PlantState& x0, double t0,
                    double t_end, const Options& options, const SampleStream& stream) {
  return run_simulation(plant, input, x0, t0, t_end, options, &stream);
}

}  // namespace flatarm::sim
