#pragma once
/// @file tracker.hpp
/// Closed-loop tracking for the single link: the hold-aware feed-forward plus a feedback on
/// the error of the flat output y = theta + alpha, from the two encoders (motor angle theta,
/// joint deflection alpha), once per control period. Real-time: no allocation, no exceptions,
/// no RTTI, no I/O; float and double.
///
/// Design (docs/tracking.md has the derivation and the numbers):
///  - The error x~ = (theta - theta*, theta' - theta*', alpha - alpha*, alpha' - alpha*') about
///    the planned motion obeys the model linearized about the move's end (Coulomb friction
///    is a constant while the motor slips one way, so it drops out), plus a motor-side
///    disturbance torque d: the mismatch in Coulomb, viscous friction and anything else the
///    motor feels.
///  - The flat map M (y = theta + alpha, y' = theta' + alpha', JL y'' = c y - Ks alpha,
///    JL y''' = c y' - Ks alpha', c = m g h cos y) takes x~ to the flat error z~ = (e, e', e'', e''').
///    In z~ the model is an integrator chain, e'''' = a . z~ + b dV, b = (Ks - c) Kg Km/(Rm JL Jh);
///    with the integral of e, dV = -((a + k) . z~ + k_i int e)/b places the five poles of the
///    error in y where the design puts them.
///  - A steady-state Kalman filter on the error model (exact zero-order-hold discretization, d
///    a random walk, the encoders' quantization as white noise) gives the rates and d from
///    the quantized angles; the filter sees the applied voltage, so saturation does not wind it.
///  - dV also cancels d (disturbance observer); the integral stops while the amplifier is
///    saturated (anti-windup at vmax). While the plan is at rest (before t1, after t2) the
///    disturbance estimate and the integral are frozen: static friction holds the motor there,
///    and an estimator or integrator that kept integrating against it would break the motor
///    loose, overshoot and stick again (hunting).
///  - After t2 (with encoders) the hold settles: the stuck link's rest y, the middle of the
///    measured y's range over a link period, is driven to y2 by creeping the motor, whatever
///    the static error's cause (friction, or a link-side Ks or m mismatch the motor-side d cannot
///    explain); at most TrackerDesign::settle_corrections times, then frozen for good.
///  - An innovation smaller than half an encoder count is no evidence of an error (the
///    prediction rounds to the count read): the filter ignores that part, so that with the exact
///    model the quantized loop outputs the feed-forward unchanged.
/// With the exact model and exact measurements the error stays zero and V is the
/// feed-forward: the loop does not spoil the exact case.

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "flatarm/feedforward.hpp"
#include "flatarm/hold.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/model.hpp"

namespace flatarm {

/// What the gains are designed from. Every field is overridable; the defaults are the design
/// of docs/tracking.md for the paper's arm with 4096-count encoders at 1 kHz.
template <class Scalar>
struct TrackerDesign {
  Scalar rate{Scalar(1000)};  ///< control rate [Hz]; the period T = 1/rate
  /// Closed-loop poles of the error in y, s = -poles[i] [rad/s]: integral + the four flat states.
  std::array<Scalar, 5> poles{{Scalar(25), Scalar(25), Scalar(25), Scalar(25), Scalar(25)}};
  Scalar counts_per_rev{Scalar(4096)};  ///< encoder resolution the filter assumes; 0: exact angles
  Scalar disturbance_noise{Scalar(5)};  ///< random-walk intensity of d [N m/sqrt(s)]
  Scalar motor_noise{Scalar(1e-4)};     ///< unmodelled motor torque [N m sqrt(s)]
  Scalar link_noise{Scalar(1e-4)};      ///< unmodelled link torque [N m sqrt(s)]
  Scalar vmax{Scalar(15)};              ///< amplifier voltage limit [V]
  /// Innovations below this fraction of a count are ignored (0.5: a prediction that rounds to
  /// the count read learns nothing from it). Unused with counts_per_rev = 0.
  Scalar deadzone{Scalar(0.5)};
  /// Hold settling (after t2, counts_per_rev > 0): when the mean of the measured y over one
  /// link period is off y2 by more than this many counts, the motor is crept to the count that
  /// cancels it. 0 turns settling off.
  Scalar settle_deadband{Scalar(0.75)};
  /// At most this many corrections after t2; then the hold is frozen for good (no hunting).
  int settle_corrections{2};
  /// A correction starts at this fraction of the model's Coulomb voltage fc Rm/(Kg Km) past the
  /// holding voltage (just short of breaking the motor loose) ...
  Scalar settle_start{Scalar(0.7)};
  /// ... and ramps at this rate [V/s] until the motor is seen to move (one count), then holds
  /// the voltage: the motor creeps at about Kg Km/(Rm (b + Kg^2 Km^2/Rm)) rad/s per volt past
  /// its breakaway (no Stribeck drop: static = kinetic friction).
  Scalar settle_ramp{Scalar(50)};
  /// A correction the way the motor last broke loose (at the end of the move, or an earlier
  /// correction) starts at this fraction of that breakaway voltage instead.
  Scalar settle_preload{Scalar(0.9)};
  /// Once loose, the motor follows a ramp to the goal lasting one link period (the jerks at its
  /// two ends cancel in the link), by a PI loop on the motor angle with both poles here [rad/s].
  Scalar settle_loop{Scalar(25)};
};

/// The gains the controller runs with: designed by design_tracker(), or set by hand.
template <class Scalar>
struct TrackerGains {
  // Unaligned storage: the gains live in caller-owned blocks (the C API's) of any alignment.
  template <int r, int c>
  using Mat =
      Eigen::Matrix<Scalar, r, c, Eigen::DontAlign | (r == 1 && c > 1 ? Eigen::RowMajor : Eigen::ColMajor)>;
  using Matrix5 = Mat<5, 5>;
  using Vector5 = Mat<5, 1>;
  Matrix5 Phi{Matrix5::Identity()};  ///< error-model transition over one period (states x~, d)
  Vector5 Gamma{Vector5::Zero()};    ///< its response to 1 V held over the period
  Mat<5, 2> L{Mat<5, 2>::Zero()};    ///< filter gain (theta, alpha)
  Mat<1, 4> K{Mat<1, 4>::Zero()};    ///< V per unit of x~
  Scalar ki{};                       ///< V per rad s of the integral of e
  Scalar kd{};                       ///< V per N m of d (the disturbance cancellation)
  Scalar period{Scalar(1e-3)};       ///< T [s]
  Scalar vmax{Scalar(15)};           ///< |V| limit [V]
  Scalar deadzone{};                 ///< [rad]: the part of an innovation inside it is ignored
  // For documentation and tests: the model in flat coordinates and the flat-state gains.
  Mat<1, 4> a{Mat<1, 4>::Zero()};   ///< e'''' = a . z~ + b dV
  Scalar b{};                       ///< [rad/(s^4 V)]
  Mat<1, 4> kz{Mat<1, 4>::Zero()};  ///< V per unit of z~
  // Hold settling (TrackerDesign::settle_*); settle_window 0: off.
  int settle_window{};              ///< samples in 1.15 periods of the link with the motor stuck
  int settle_corrections{};         ///< corrections allowed after t2
  Scalar settle_deadband{};         ///< [rad] of y
  Scalar settle_count{};            ///< one encoder count [rad]
  Scalar settle_theta_per_y{};      ///< motor angle that moves the stuck link's rest y by 1 rad
  Scalar settle_start{};            ///< [V] past the holding voltage
  Scalar settle_preload{};          ///< fraction of a breakaway voltage seen
  Scalar settle_ramp{};             ///< [V/s]
  Scalar settle_link_period{};      ///< 2 pi/w of the link with the motor stuck [s]
  Scalar settle_speed{};            ///< motor speed per volt past breakaway [rad/(s V)]
  Scalar settle_kp{}, settle_ki{};  ///< the creep's position loop [V/rad], [V/(rad s)]
};

enum class TrackerResult : std::uint8_t {
  Ok = 0,
  InvalidDesign,    ///< a design value is not finite or out of range
  NotControllable,  ///< the model gives no path from V to y (b == 0) or a singular flat map
  FilterDiverged,   ///< the Kalman iteration did not converge
};

constexpr const char* describe(TrackerResult r) noexcept {
  switch (r) {
    case TrackerResult::Ok: return "ok";
    case TrackerResult::InvalidDesign: return "invalid tracker design value";
    case TrackerResult::NotControllable: return "model not controllable from the voltage";
    case TrackerResult::FilterDiverged: return "observer design did not converge";
  }
  return "unknown tracker result";
}

namespace detail {

/// exp(X) by scaling and squaring of the Taylor series (design time only).
template <class Scalar, int n>
Eigen::Matrix<Scalar, n, n> expm(const Eigen::Matrix<Scalar, n, n>& X) noexcept {
  using Mat = Eigen::Matrix<Scalar, n, n>;
  Scalar norm = X.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  while (norm > Scalar(0.25) && squarings < 60) norm *= Scalar(0.5), ++squarings;
  const Mat Y = X * std::ldexp(Scalar(1), -squarings);
  Mat E = Mat::Identity(), term = Mat::Identity();
  for (int k = 1; k <= 16; ++k) {
    term = (term * Y) / Scalar(k);
    E += term;
  }
  for (int i = 0; i < squarings; ++i) E = (E * E).eval();
  return E;
}

template <class Scalar>
bool finite_positive(Scalar v) noexcept {
  return std::isfinite(v) && v > Scalar(0);
}

}  // namespace detail

template <class Scalar>
TrackerResult design_tracker(const Model<Scalar>& md, const TrackerDesign<Scalar>& d, Scalar y_lin,
                             TrackerGains<Scalar>& out) noexcept;

namespace detail {
template <class To, class From>
Model<To> cast_model(const Model<From>& m) noexcept {
  Model<To> o;
  o.mgh = To(m.mgh), o.Ks = To(m.Ks), o.inv_Ks = To(m.inv_Ks), o.JL = To(m.JL), o.Jh = To(m.Jh);
  o.b = To(m.b), o.fc = To(m.fc), o.k_emf = To(m.k_emf), o.amps_per_nm = To(m.amps_per_nm), o.Rm = To(m.Rm);
  o.alpha_per_sin = To(m.alpha_per_sin), o.alpha_per_yddot = To(m.alpha_per_yddot);
  o.volts_per_nm = To(m.volts_per_nm);
  return o;
}
}  // namespace detail

/// Designs the gains for the model linearized about y_lin (the move's end is a good choice).
/// On failure `out` is unchanged.
template <class Scalar>
TrackerResult design_tracker(const Model<Scalar>& md, const TrackerDesign<Scalar>& d, Scalar y_lin,
                             TrackerGains<Scalar>& out) noexcept {
  using M4 = Eigen::Matrix<Scalar, 4, 4>;
  using M5 = Eigen::Matrix<Scalar, 5, 5>;
  using M6 = Eigen::Matrix<Scalar, 6, 6>;
  using V5 = Eigen::Matrix<Scalar, 5, 1>;
  bool ok = detail::finite_positive(d.rate) && detail::finite_positive(d.disturbance_noise) &&
            detail::finite_positive(d.motor_noise) && detail::finite_positive(d.link_noise) &&
            detail::finite_positive(d.vmax) && std::isfinite(d.deadzone) && d.deadzone >= Scalar(0) &&
            std::isfinite(d.counts_per_rev) && d.counts_per_rev >= Scalar(0) && std::isfinite(y_lin) &&
            std::isfinite(d.settle_deadband) && d.settle_deadband >= Scalar(0) && d.settle_corrections >= 0 &&
            std::isfinite(d.settle_start) && d.settle_start >= Scalar(0) &&
            detail::finite_positive(d.settle_ramp) && detail::finite_positive(d.settle_loop);
  for (Scalar p : d.poles) ok = ok && detail::finite_positive(p);
  if (!ok) return TrackerResult::InvalidDesign;
  if constexpr (!std::is_same_v<Scalar, double>) {
    // The Riccati iteration needs double's range (the quantization variance is ~1e-7 rad^2 and
    // the gains ~1e3): design in double, run in Scalar. Design time only.
    TrackerDesign<double> dd;
    dd.rate = double(d.rate);
    for (std::size_t i = 0; i < 5; ++i) dd.poles[i] = double(d.poles[i]);
    dd.counts_per_rev = double(d.counts_per_rev);
    dd.disturbance_noise = double(d.disturbance_noise);
    dd.motor_noise = double(d.motor_noise);
    dd.link_noise = double(d.link_noise);
    dd.vmax = double(d.vmax);
    dd.deadzone = double(d.deadzone);
    dd.settle_deadband = double(d.settle_deadband);
    dd.settle_corrections = d.settle_corrections;
    dd.settle_start = double(d.settle_start);
    dd.settle_ramp = double(d.settle_ramp);
    dd.settle_preload = double(d.settle_preload);
    dd.settle_loop = double(d.settle_loop);
    TrackerGains<double> gd;
    const TrackerResult r = design_tracker(detail::cast_model<double>(md), dd, double(y_lin), gd);
    if (r != TrackerResult::Ok) return r;
    TrackerGains<Scalar> g;
    g.Phi = gd.Phi.template cast<Scalar>();
    g.Gamma = gd.Gamma.template cast<Scalar>();
    g.L = gd.L.template cast<Scalar>();
    g.K = gd.K.template cast<Scalar>();
    g.a = gd.a.template cast<Scalar>();
    g.kz = gd.kz.template cast<Scalar>();
    g.ki = Scalar(gd.ki), g.kd = Scalar(gd.kd), g.period = Scalar(gd.period), g.vmax = Scalar(gd.vmax);
    g.deadzone = Scalar(gd.deadzone), g.b = Scalar(gd.b);
    g.settle_window = gd.settle_window, g.settle_corrections = gd.settle_corrections;
    g.settle_deadband = Scalar(gd.settle_deadband), g.settle_count = Scalar(gd.settle_count);
    g.settle_theta_per_y = Scalar(gd.settle_theta_per_y);
    g.settle_start = Scalar(gd.settle_start), g.settle_ramp = Scalar(gd.settle_ramp);
    g.settle_preload = Scalar(gd.settle_preload);
    g.settle_link_period = Scalar(gd.settle_link_period);
    g.settle_speed = Scalar(gd.settle_speed), g.settle_kp = Scalar(gd.settle_kp),
    g.settle_ki = Scalar(gd.settle_ki);
    out = g;
    return r;
  } else {
    const Scalar T = Scalar(1) / d.rate;
    const Scalar gv = Scalar(1) / md.volts_per_nm;  // motor torque per volt at standstill
    const Scalar Bm = md.b + gv * md.k_emf;         // viscous plus back-emf damping
    const Scalar c = md.mgh * std::cos(y_lin);      // gravity stiffness of the link about y_lin
    const Scalar iJh = Scalar(1) / md.Jh, iJL = Scalar(1) / md.JL;

    // Continuous error model, states (theta~, theta~', alpha~, alpha~', d), input dV.
    M5 A = M5::Zero();
    V5 B = V5::Zero();
    A(0, 1) = 1;
    A(1, 1) = -Bm * iJh, A(1, 2) = md.Ks * iJh, A(1, 4) = iJh;
    A(2, 3) = 1;
    A(3, 0) = c * iJL, A(3, 1) = Bm * iJh, A(3, 2) = (c - md.Ks) * iJL - md.Ks * iJh, A(3, 4) = -iJh;
    B(1) = gv * iJh, B(3) = -gv * iJh;

    // Flat coordinates and the companion form of the motion part.
    M4 Mflat = M4::Zero();
    Mflat(0, 0) = 1, Mflat(0, 2) = 1;
    Mflat(1, 1) = 1, Mflat(1, 3) = 1;
    Mflat(2, 0) = c * iJL, Mflat(2, 2) = (c - md.Ks) * iJL;
    Mflat(3, 1) = c * iJL, Mflat(3, 3) = (c - md.Ks) * iJL;
    const Scalar det = Mflat.determinant();
    if (!(std::fabs(det) > Scalar(0)) || !std::isfinite(det)) return TrackerResult::NotControllable;
    const M4 Az = Mflat * A.template topLeftCorner<4, 4>() * Mflat.inverse();
    const Scalar bz = (Mflat * B.template head<4>())(3);
    if (!(std::fabs(bz) > Scalar(0)) || !std::isfinite(bz)) return TrackerResult::NotControllable;

    // prod (s + p_i) = s^5 + poly[4] s^4 + ... + poly[0], one factor at a time.
    Scalar poly[6] = {1, 0, 0, 0, 0, 0};
    for (int i = 0; i < 5; ++i) {
      const Scalar p = d.poles[static_cast<std::size_t>(i)];
      for (int j = i + 1; j >= 1; --j) poly[j] = poly[j - 1] + p * poly[j];
      poly[0] = p * poly[0];
    }
    TrackerGains<Scalar> g;
    g.a = Az.row(3);
    g.b = bz;
    for (int j = 0; j < 4; ++j) g.kz(j) = (g.a(j) + poly[j + 1]) / bz;
    g.ki = poly[0] / bz;
    g.K = g.kz * Mflat;
    g.kd = -Scalar(1) / gv;

    // Exact zero-order-hold discretization: exp([[A, B], [0, 0]] T).
    M6 X = M6::Zero();
    X.template topLeftCorner<5, 5>() = A * T;
    X.template topRightCorner<5, 1>() = B * T;
    const M6 E = detail::expm<Scalar, 6>(X);
    g.Phi = E.template topLeftCorner<5, 5>();
    g.Gamma = E.template topRightCorner<5, 1>();

    // Steady-state Kalman gain (current-estimate form) by iterating the Riccati recursion.
    V5 gm = V5::Zero(), gl = V5::Zero(), gd = V5::Zero();
    gm(1) = iJh, gm(3) = -iJh;
    gl(3) = iJL;
    gd(4) = 1;
    const M5 Q = T * (d.motor_noise * d.motor_noise * gm * gm.transpose() +
                      d.link_noise * d.link_noise * gl * gl.transpose() +
                      d.disturbance_noise * d.disturbance_noise * gd * gd.transpose());
    const Scalar q =
        d.counts_per_rev > Scalar(0) ? Scalar(6.283185307179586477) / d.counts_per_rev : Scalar(1e-6);
    const Scalar r = q * q / Scalar(12);
    Eigen::Matrix<Scalar, 2, 5> C = Eigen::Matrix<Scalar, 2, 5>::Zero();
    C(0, 0) = 1, C(1, 2) = 1;
    M5 P = Q + M5::Identity() * r;
    Eigen::Matrix<Scalar, 5, 2> L = Eigen::Matrix<Scalar, 5, 2>::Zero();
    bool converged = false;
    const Scalar tol = sizeof(Scalar) >= 8 ? Scalar(1e-10) : Scalar(1e-5);
    for (int it = 0; it < 100000 && !converged; ++it) {
      Eigen::Matrix<Scalar, 2, 2> S = C * P * C.transpose();
      S(0, 0) += r, S(1, 1) += r;
      const Eigen::Matrix<Scalar, 5, 2> Ln = P * C.transpose() * S.inverse();
      const M5 Pplus = (M5::Identity() - Ln * C) * P;
      P = g.Phi * Pplus * g.Phi.transpose() + Q;
      P = (Scalar(0.5) * (P + P.transpose())).eval();
      const Scalar change = (Ln - L).cwiseAbs().maxCoeff(), size = Ln.cwiseAbs().maxCoeff();
      L = Ln;
      if (!std::isfinite(size)) return TrackerResult::FilterDiverged;
      converged = it > 10 && change <= tol * size;
    }
    if (!converged) return TrackerResult::FilterDiverged;
    g.L = L;
    g.period = T;
    g.vmax = d.vmax;
    g.deadzone = d.counts_per_rev > Scalar(0) ? d.deadzone * q : Scalar(0);
    // Settling: with the motor stuck the link is an undamped oscillator, JL y'' = c y - Ks (y - theta),
    // at w = sqrt((Ks - c)/JL) about y = Ks theta/(Ks - c): the mean over one period is its rest.
    const Scalar w_link = std::sqrt((md.Ks - c) * iJL);
    if (d.counts_per_rev > Scalar(0) && d.settle_deadband > Scalar(0) && d.settle_corrections > 0 &&
        std::isfinite(w_link) && w_link > Scalar(0)) {
      const Scalar n = std::round(Scalar(1.15) * Scalar(6.283185307179586477) / (w_link * T));
      g.settle_window = n >= Scalar(1) && n < Scalar(1e6) ? static_cast<int>(n) : 0;
    }
    g.settle_link_period = Scalar(6.283185307179586477) / w_link;
    g.settle_corrections = d.settle_corrections;
    g.settle_deadband = d.settle_deadband * q;
    g.settle_count = q;
    g.settle_theta_per_y = (md.Ks - c) / md.Ks;
    g.settle_start = d.settle_start * md.fc * md.volts_per_nm;
    g.settle_ramp = d.settle_ramp;
    g.settle_preload = d.settle_preload;
    // Sliding, the motor is a velocity source: speed = gv (V - V_breakaway)/Bm (time constant
    // Jh/Bm, 7 ms). The creep's PI loop on the motor angle puts both poles at settle_loop.
    g.settle_speed = gv / Bm;
    g.settle_kp = Scalar(2) * d.settle_loop / g.settle_speed;
    g.settle_ki = d.settle_loop * d.settle_loop / g.settle_speed;
    out = g;
    return TrackerResult::Ok;
  }
}

/// One control cycle's result.
template <class Scalar>
struct TrackerOutput {
  Scalar voltage{};       ///< V to hold over [t_k, t_k + T): feed-forward + feedback, within +-vmax
  Scalar feedforward{};   ///< the hold-aware feed-forward part [V]
  Scalar feedback{};      ///< voltage - feedforward (after the limit) [V]
  Scalar error{};         ///< estimated y - y* at t_k [rad]
  Scalar disturbance{};   ///< estimated motor-side disturbance torque [N m]
  bool saturated{false};  ///< the limit cut the voltage this cycle
  bool measured{true};    ///< false: a measurement was not finite; the feed-forward alone is output
};

/// The controller: the filter's and the integral's state between cycles.
template <class ScalarT>
class Tracker {
 public:
  using Scalar = ScalarT;
  using SampleType = BasicSample<Scalar, Jet<Scalar>, MotionState<Scalar>>;

  /// Designs the gains from the model (see design_tracker()) and resets. On failure *this is
  /// unchanged.
  TrackerResult configure(const Model<Scalar>& model, const TrackerDesign<Scalar>& design,
                          Scalar y_lin) noexcept {
    TrackerGains<Scalar> g;
    const TrackerResult r = design_tracker(model, design, y_lin, g);
    if (r != TrackerResult::Ok) return r;
    gains_ = g;
    reset();
    return r;
  }
  /// Gains set by hand (overrides the design) and a reset.
  void set_gains(const TrackerGains<Scalar>& g) noexcept {
    gains_ = g;
    reset();
  }
  const TrackerGains<Scalar>& gains() const noexcept { return gains_; }
  Scalar period() const noexcept { return gains_.period; }

  /// Zero error, zero disturbance, zero integral: the arm is where the plan starts.
  void reset() noexcept {
    x_.setZero();
    integral_ = Scalar(0);
    settle_ = Settle{};
  }

  /// One cycle at t_k: encoder angles theta, alpha at t_k and the plan's hold sample for
  /// [t_k, t_k + T) (sample_hold(); its states are at hold.t, between t_k and t_k + T).
  void update(Scalar t_k, Scalar theta, Scalar alpha, const SampleType& hold,
              TrackerOutput<Scalar>& out) noexcept {
    const TrackerGains<Scalar>& g = gains_;
    out.feedforward = hold.x.voltage;
    const bool moving = hold.phase == Phase::Moving;
    // The planned angles back at t_k from the hold sample (Taylor; O(h^3), h <= T).
    const Scalar h = hold.t - t_k, hh = Scalar(0.5) * h * h;
    const Scalar theta_ref = hold.x.theta - h * hold.x.theta_dot + hh * hold.x.theta_ddot;
    const Scalar alpha_ref = hold.x.alpha - h * hold.x.alpha_dot + hh * hold.x.alpha_ddot;
    out.measured = std::isfinite(theta) && std::isfinite(alpha) && std::isfinite(hold.x.voltage);
    if (out.measured) {
      // Correct the prediction with the measured error; at rest d is frozen (see the file comment).
      // A prediction that rounds to the measured count agrees with it: only the part of the
      // innovation beyond half a count is evidence (otherwise the filter would chase the
      // quantization and put its sawtooth into V).
      const Scalar r0 = dead(theta - theta_ref - x_(0), g.deadzone);
      const Scalar r1 = dead(alpha - alpha_ref - x_(2), g.deadzone);
      const int rows = moving ? 5 : 4;
      for (int i = 0; i < rows; ++i) x_(i) += g.L(i, 0) * r0 + g.L(i, 1) * r1;
    }
    const Scalar e = x_(0) + x_(2);
    Scalar dv = -(g.K(0) * x_(0) + g.K(1) * x_(1) + g.K(2) * x_(2) + g.K(3) * x_(3)) - g.ki * integral_ +
                g.kd * x_(4);
    if (!out.measured) dv = Scalar(0);
    Scalar v = out.feedforward + dv;
    out.saturated = false;
    bool creeping = false;
    if (moving && out.measured) {
      // The voltage that kept the motor sliding at the end of the move: its breakaway that way.
      settle_.v_last = v;
      settle_.v_last_sign = hold.x.theta_dot >= Scalar(0) ? Scalar(1) : Scalar(-1);
    }
    if (hold.phase == Phase::After && out.measured && g.settle_window > 0)
      creeping = settle(theta - theta_ref, alpha - alpha_ref, out.feedforward, v);
    if (v > g.vmax) v = g.vmax, out.saturated = true;
    if (v < -g.vmax) v = -g.vmax, out.saturated = true;
    if (!std::isfinite(v)) v = Scalar(0);
    const Scalar applied = v - out.feedforward;
    // Integrate while the plan moves, unless that would drive the amplifier further into its
    // limit. At rest static friction holds the motor: an integral would wind against it until
    // the motor broke loose, overshoot and stuck again (hunting); frozen, V at rest settles to
    // a constant and the motor stays put.
    const bool winding = out.saturated && ((v > Scalar(0)) == (e < Scalar(0)));
    if (out.measured && !winding && moving) integral_ += g.period * e;
    out.voltage = v;
    out.feedback = applied;
    out.error = e;
    out.disturbance = x_(4);
    // Predict to t_k + T with the voltage actually applied. Not while a settling correction
    // drives the motor against static friction, which the error model does not have: settle()
    // restarts the filter from the encoders when the correction ends.
    if (out.measured && std::isfinite(applied) && !creeping) x_ = g.Phi * x_ + g.Gamma * applied;
  }

 private:
  static Scalar dead(Scalar r, Scalar w) noexcept { return r > w ? r - w : (r < -w ? r + w : Scalar(0)); }

  /// Hold settling after t2, from the measured errors of theta and alpha (quantized). The
  /// frozen hold leaves the motor stuck wherever the move ended: a static error of y, whatever
  /// its cause (friction, or a link-side mismatch in Ks or m that the motor-side disturbance
  /// cannot explain). Averaging the measured y over one link period gives the stuck link's rest
  /// y (the undamped oscillation averages out); when it is outside the deadband, the motor is
  /// crept to the count that moves it to y2: the voltage jumps to just short of breakaway,
  /// ramps until the motor is seen to move, then holds, and falls back to the hold when the
  /// motor angle reaches the goal. At most settle_corrections times, then frozen for good.
  /// Returns true while a correction overrides v.
  bool settle(Scalar th, Scalar al, Scalar ff, Scalar& v) noexcept {
    const TrackerGains<Scalar>& g = gains_;
    Settle& st = settle_;
    const Scalar half = Scalar(0.5) * g.settle_count;
    if (st.stage == Settle::Done) return false;
    if (st.stage == Settle::Averaging && st.n == 0 && st.corrections == 0 && st.learned_sign == Scalar(0))
      st.learned = st.v_last_sign * (st.v_last - ff), st.learned_sign = st.v_last_sign;
    if (st.stage == Settle::Averaging) {
      // A stuck motor's reading is a count, up to half a count off; where a correction stopped it
      // is known better: at the edge of the count it had just entered.
      const Scalar th_best = st.edge_valid && th == st.edge_count ? st.edge : th;
      const Scalar y = th_best + al;
      if (st.n == 0 || y > st.y_max) st.y_max = y;
      if (st.n == 0 || y < st.y_min) st.y_min = y;
      st.sum_theta = (st.n == 0 ? Scalar(0) : st.sum_theta) + th_best;
      if (++st.n < g.settle_window) return false;
      // The motor's mean: its count without noise, finer than a count with it.
      const Scalar mean_y = Scalar(0.5) * (st.y_max + st.y_min), mean_theta = st.sum_theta / Scalar(st.n);
      st.n = 0;
      if (!(std::fabs(mean_y) > g.settle_deadband) || st.corrections >= g.settle_corrections) {
        st.stage = Settle::Done;
        return false;
      }
      st.goal = mean_theta - g.settle_theta_per_y * mean_y;
      st.from = mean_theta;
      st.sign = mean_y > Scalar(0) ? Scalar(-1) : Scalar(1);
      // Start short of the breakaway: a fraction of the one seen that way last (at the end of the
      // move or of a correction), else of the model's Coulomb voltage.
      st.push = st.learned > Scalar(0) && st.sign * st.learned_sign > Scalar(0)
                    ? g.settle_preload * st.learned
                    : g.settle_start;
      st.time = Scalar(0);
      st.stage = Settle::Waiting;
      ++st.corrections;
    }
    if (st.stage == Settle::Waiting) {
      // The breakaway is close to a step of the stuck link's rest: it leaves the least
      // oscillation when the link is at its turning point on the side the rest moves to. Wait
      // (preloaded) for the measured y to get within half a count of it, at most a link period.
      const Scalar y = th + al, turn = st.sign > Scalar(0) ? st.y_max : st.y_min;
      st.time += g.period;
      if (st.sign * (y - turn) < -half && st.time < g.settle_link_period) {
        v = ff + st.sign * st.push;
        return true;
      }
      st.time = Scalar(0);
      st.stage = Settle::Ramping;
    }
    // Ramping or Creeping: stop at the goal's count (or after a second without getting there).
    // Arrived: the reading reached the count whose entering edge is the nearest to the goal.
    const bool arrived = st.sign * (th - st.goal) >= Scalar(0);
    st.time += g.period;
    if (arrived || st.time > Scalar(1)) {
      st.stage = Settle::Averaging;
      st.edge_valid = arrived;
      st.edge_count = th;
      st.edge = th - st.sign * half;
      // Restart the filter from the encoders: the arm is (nearly) at rest again.
      x_(0) = th, x_(1) = Scalar(0), x_(2) = al, x_(3) = Scalar(0);
      return false;
    }
    if (st.stage == Settle::Ramping) {
      if (st.sign * (th - st.from) >= half) {
        // Loose, and at the edge of the next count: it broke away about t ago, t the time a
        // speed growing at settle_speed r takes to cover half a count; the ramp was r t past
        // the breakaway voltage then, half of it is kept.
        const Scalar t = std::sqrt(g.settle_count / (g.settle_speed * g.settle_ramp));
        st.push -= Scalar(0.5) * g.settle_ramp * t;
        st.learned = st.push, st.learned_sign = st.sign;
        // One link period from here to the goal: the link's responses to the start and the end
        // of a constant speed cancel (for the model's link).
        st.speed = std::fabs(st.goal - st.from) / g.settle_link_period;
        st.from += st.sign * half;
        st.ramp_time = Scalar(0);
        st.stage = Settle::Creeping;
      } else {
        st.push += g.settle_ramp * g.period;
        v = ff + st.sign * st.push;
        return true;
      }
    }
    // Creeping: a PI loop on the motor angle along the ramp to the goal, on top of the
    // breakaway voltage (the integral corrects its estimate).
    st.ramp_time += g.period;
    Scalar ref = st.from + st.sign * st.speed * st.ramp_time;
    if (st.sign * (ref - st.goal) > Scalar(0)) ref = st.goal;
    const Scalar err = st.sign * (ref - th);
    st.push += g.settle_ki * g.period * err;
    v = ff + st.sign * (st.push + st.speed / g.settle_speed + g.settle_kp * err);
    return true;
  }

  struct Settle {
    enum Stage : std::uint8_t { Averaging, Waiting, Ramping, Creeping, Done };
    Stage stage{Averaging};
    int n{};            ///< samples in the average so far
    int corrections{};  ///< corrections started
    Scalar y_max{}, y_min{}, sum_theta{};
    Scalar goal{}, from{}, sign{}, push{}, time{}, speed{}, ramp_time{};
    Scalar learned{}, learned_sign{}, v_last{}, v_last_sign{};
    bool edge_valid{false};       ///< the motor stopped just past a count's edge ...
    Scalar edge_count{}, edge{};  ///< ... reading edge_count, at the edge
  };

  TrackerGains<Scalar> gains_{};
  typename TrackerGains<Scalar>::Vector5 x_{TrackerGains<Scalar>::Vector5::Zero()};
  Scalar integral_{};
  Settle settle_{};
};

/// One cycle of generator + controller: the hold sample of `ff` over [t_k, t_k + T) and the
/// tracker's voltage for it. Returns the sample's phase.
template <class FF, class Scalar>
inline Phase track(const FF& ff, Tracker<Scalar>& tracker, Scalar t_k, Scalar theta, Scalar alpha,
                   TrackerOutput<Scalar>& out, HoldRule rule = HoldRule::Middle) noexcept {
  typename Tracker<Scalar>::SampleType s{};
  const Phase phase = sample_hold(ff, t_k, tracker.period(), s, rule);
  tracker.update(t_k, theta, alpha, s, out);
  return phase;
}

}  // namespace flatarm
