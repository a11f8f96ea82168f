#pragma once
/// @file limits.hpp
/// Amplifier and structural limits, and a guaranteed bound of each limited quantity over a
/// time interval of a move (the building block of minimum-time planning, see min_time.hpp).
///
/// Why the bound is safe: on a cell [t_m - r, t_m + r] every limited quantity f is
/// f = f_s + c sgn(theta'), with f_s smooth and c constant (0 for alpha). Then
///   sup |f| <= max over the signs sigma that theta' can take on the cell of |f_s(t_m) + c sigma|
///              + r sup_cell |f_s'|
/// (mean-value theorem on the smooth part). sup |f_s'| is bounded from above by the triangle
/// inequality over the terms of the closed-form f_s', each factor bounded on the cell:
/// |y^(k)| <= sum_j |y^(k+j)(t_m)| r^j / j! is exact for the degree-9 polynomial (finite Taylor
/// series), |sin y|, |cos y| by their midpoint value plus the bound on |y - y(t_m)|, capped at 1.
/// The signs of theta' come from the same kind of bound on theta' (|theta''| on the cell).
/// No sampling is trusted: every t of the cell is covered.

#include <cmath>
#include <cstdint>
#include <limits>

#include "flatarm/inverse.hpp"
#include "flatarm/jet.hpp"
#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"

namespace flatarm {

/// Which limit binds (or is violated).
enum class Quantity : std::uint8_t { None = 0, Voltage, Torque, Deflection, Current };

constexpr const char* describe(Quantity q) noexcept {
  switch (q) {
    case Quantity::None: return "none";
    case Quantity::Voltage: return "voltage";
    case Quantity::Torque: return "torque";
    case Quantity::Deflection: return "deflection";
    case Quantity::Current: return "current";
  }
  return "unknown";
}

inline constexpr int kQuantityCount = 4;

/// Symmetric limits |V| <= voltage, |tau| <= torque, |alpha| <= deflection, |i| <= current.
/// A limit that is +infinity (the default) is absent.
template <class Scalar>
struct Limits {
  Scalar voltage{std::numeric_limits<Scalar>::infinity()};     ///< [V]
  Scalar torque{std::numeric_limits<Scalar>::infinity()};      ///< motor-side torque [N m]
  Scalar deflection{std::numeric_limits<Scalar>::infinity()};  ///< joint deflection [rad]
  Scalar current{std::numeric_limits<Scalar>::infinity()};     ///< armature current [A]

  /// The amplifier's limits (vmax, imax); torque and deflection absent.
  static constexpr Limits amplifier(const Amplifier<Scalar>& a = {}) noexcept {
    Limits l{};
    l.voltage = a.vmax;
    l.current = a.imax;
    return l;
  }

  constexpr Scalar of(Quantity q) const noexcept {
    switch (q) {
      case Quantity::Voltage: return voltage;
      case Quantity::Torque: return torque;
      case Quantity::Deflection: return deflection;
      case Quantity::Current: return current;
      case Quantity::None: break;
    }
    return std::numeric_limits<Scalar>::infinity();
  }

  /// Every limit is positive (or absent); NaN and <= 0 are invalid.
  bool valid() const noexcept {
    for (int k = 1; k <= kQuantityCount; ++k)
      if (!(of(static_cast<Quantity>(k)) > Scalar(0))) return false;
    return true;
  }
};

/// |V|, |tau|, |alpha|, |i| as one array, indexed by Quantity - 1.
template <class Scalar>
struct Magnitudes {
  Scalar v[kQuantityCount]{};
  Scalar& operator[](Quantity q) noexcept { return v[static_cast<int>(q) - 1]; }
  Scalar operator[](Quantity q) const noexcept { return v[static_cast<int>(q) - 1]; }
};

/// The actual magnitudes at one instant (the inverse, Coulomb sign included).
template <class Scalar>
inline Magnitudes<Scalar> magnitudes(const MotionState<Scalar>& x) noexcept {
  Magnitudes<Scalar> m{};
  m[Quantity::Voltage] = std::fabs(x.voltage);
  m[Quantity::Torque] = std::fabs(x.torque);
  m[Quantity::Deflection] = std::fabs(x.alpha);
  m[Quantity::Current] = std::fabs(x.current);
  return m;
}

/// The limit most exceeded, relative to its value (None when all hold: m <= limit).
template <class Scalar>
inline Quantity worst(const Magnitudes<Scalar>& m, const Limits<Scalar>& l, Scalar& ratio) noexcept {
  Quantity q = Quantity::None;
  ratio = Scalar(0);
  for (int k = 1; k <= kQuantityCount; ++k) {
    const Quantity qk = static_cast<Quantity>(k);
    const Scalar r = m[qk] / l.of(qk);  // 0 for an absent (infinite) limit
    if (r > ratio) {
      ratio = r;
      if (r > Scalar(1)) q = qk;
    }
  }
  return q;
}

/// Derivatives 0..9 (enough for the degree-9 polynomial) of y at one instant.
inline constexpr int kCellJet = 10;

/// Guaranteed upper bounds of |V|, |tau|, |alpha|, |i| over [t_m - r, t_m + r], from the
/// derivatives d[k] = y^(k)(t_m), k = 0..9 (all higher ones vanish), and the actual values at t_m.
/// See the file comment for why they are upper bounds.
template <class Scalar>
inline Magnitudes<Scalar> cell_bound(const Model<Scalar>& md, const Scalar (&d)[kCellJet], Scalar r,
                                     Magnitudes<Scalar>& at_mid) noexcept {
  using std::fabs;
  // Y[k] >= |y^(k)| on the cell: the Taylor series about t_m is finite.
  Scalar Y[6];
  for (int k = 0; k < 6; ++k) {
    Scalar acc = Scalar(0);
    for (int j = kCellJet - 1 - k; j >= 0; --j) acc = acc * r / Scalar(j + 1) + fabs(d[k + j]);
    Y[k] = acc;
  }
  const Scalar dy = Y[0] - fabs(d[0]);  // >= |y - y(t_m)| on the cell
  const Scalar S = std::fmin(Scalar(1), fabs(std::sin(d[0])) + dy);
  const Scalar C = std::fmin(Scalar(1), fabs(std::cos(d[0])) + dy);
  const Scalar G = fabs(md.mgh);

  // Actual values at t_m, and the smooth parts (Coulomb removed).
  Jet<Scalar> jet{d[0], d[1], d[2], d[3], d[4]};
  MotionState<Scalar> x{};
  inverse(md, jet, x);
  at_mid = magnitudes(x);
  const Scalar volts_per_nm = md.volts_per_nm;
  const Scalar coulomb = md.fc * sgn(x.theta_dot);
  const Scalar tau_s = x.torque - coulomb;
  const Scalar v_s = x.voltage - volts_per_nm * coulomb;

  // Bounds of the first derivatives on the cell (triangle inequality, term by term):
  //   alpha'   = (G c y1 - JL y3)/Ks
  //   theta''  = y2 - (G (c y2 - s y1^2) - JL y4)/Ks
  //   theta''' = y3 - (G (c y3 - 3 s y1 y2 - c y1^3) - JL y5)/Ks
  //   tau_s'   = Jh theta''' - (G c y1 - JL y3) + b theta''
  //   V_s'     = Rm/(eta Kg Km) tau_s' + Kg Km theta''
  const Scalar inv_Ks = md.inv_Ks;
  const Scalar d_alpha = (G * C * Y[1] + md.JL * Y[3]) * inv_Ks;
  const Scalar d2_theta = Y[2] + (G * (C * Y[2] + S * Y[1] * Y[1]) + md.JL * Y[4]) * inv_Ks;
  const Scalar d3_theta =
      Y[3] + (G * (C * Y[3] + Scalar(3) * S * Y[1] * Y[2] + C * Y[1] * Y[1] * Y[1]) + md.JL * Y[5]) * inv_Ks;
  const Scalar d_tau = md.Jh * d3_theta + G * C * Y[1] + md.JL * Y[3] + md.b * d2_theta;
  const Scalar d_volt = volts_per_nm * d_tau + md.k_emf * d2_theta;

  // The Coulomb signs theta' can take on the cell.
  const Scalar w_lo = x.theta_dot - r * d2_theta, w_hi = x.theta_dot + r * d2_theta;
  const bool pos = w_hi > Scalar(0), neg = w_lo < Scalar(0);
  auto worst_sign = [&](Scalar smooth, Scalar c) noexcept {
    Scalar m = (w_lo <= Scalar(0) && w_hi >= Scalar(0)) ? fabs(smooth) : Scalar(0);
    if (pos) m = std::fmax(m, fabs(smooth + c));
    if (neg) m = std::fmax(m, fabs(smooth - c));
    return m;
  };

  Magnitudes<Scalar> out{};
  out[Quantity::Deflection] = fabs(x.alpha) + r * d_alpha;
  out[Quantity::Torque] = worst_sign(tau_s, md.fc) + r * d_tau;
  out[Quantity::Voltage] = worst_sign(v_s, volts_per_nm * md.fc) + r * d_volt;
  out[Quantity::Current] = out[Quantity::Torque] * md.amps_per_nm;
  return out;
}

}  // namespace flatarm
