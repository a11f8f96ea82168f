#pragma once
/// @file model.hpp
/// Parameters turned into the constants the inverse uses, computed once per plan
/// (Pinocchio-style: immutable parameters, precomputed model).

#include <cmath>

#include "flatarm/jet.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

template <class Scalar>
struct MotionState;

/// The single-link arm model (the arm-model concept of feedforward.hpp, with one motor).
template <class ScalarT>
struct Model {
  using Scalar = ScalarT;
  using Flat = Jet<Scalar>;
  using State = MotionState<Scalar>;
  static constexpr int kMotors = 1;

  Scalar mgh{};              ///< m g h [N m], negative with the paper's g
  Scalar Ks{};               ///< joint stiffness
  Scalar inv_Ks{};           ///< 1/Ks
  Scalar JL{};               ///< link inertia
  Scalar Jh{};               ///< hub inertia
  Scalar b{};                ///< viscous friction
  Scalar fc{};               ///< Coulomb friction
  Scalar k_emf{};            ///< Kg Km: back-emf per motor-side rad/s [V s/rad]
  Scalar amps_per_nm{};      ///< 1/(eta_g eta_m Kg Km): armature current per motor-side torque [A/(N m)]
  Scalar Rm{};               ///< armature resistance
  Scalar alpha_per_sin{};    ///< mgh/Ks: alpha = alpha_per_sin sin y - alpha_per_yddot y''
  Scalar alpha_per_yddot{};  ///< JL/Ks
  Scalar volts_per_nm{};     ///< Rm/(eta_g eta_m Kg Km): resistive voltage per motor-side torque
  /// Bound of the inverse's terms per U^2 when every |y^(r)| <= U >= 1 (Generator's cheap range
  /// check before a build): depends on the model only, so it is formed here, once. Not itself
  /// checked: when it overflows, the cheap check fails and the exact one decides.
  Scalar range_gain{};

  /// Precomputes from validated parameters, unchecked (see make()).
  static constexpr Model from(const Parameters<Scalar>& p) noexcept {
    Model out{};
    out.mgh = p.m * p.g * p.h;
    out.Ks = p.Ks;
    out.inv_Ks = Scalar(1) / p.Ks;
    out.JL = p.JL;
    out.Jh = p.Jh;
    out.b = p.b;
    out.fc = p.fc;
    out.k_emf = p.Kg * p.Km;
    out.amps_per_nm = Scalar(1) / (p.eta_g * p.eta_m * p.Kg * p.Km);
    out.Rm = p.Rm;
    out.alpha_per_sin = out.mgh * out.inv_Ks;
    out.alpha_per_yddot = out.JL * out.inv_Ks;
    out.volts_per_nm = out.Rm * out.amps_per_nm;
    // The terms of detail::inverse_bound (generator.hpp) per U^2.
    const Scalar A = std::fabs(out.alpha_per_sin), G = std::fabs(out.mgh) + out.JL;
    const Scalar rate = Scalar(1) + A + out.alpha_per_yddot;
    const Scalar torque = out.Jh * (Scalar(1) + A + rate) + out.b * rate + G + out.fc;
    out.range_gain =
        Scalar(1) + G * out.inv_Ks + (out.amps_per_nm + out.volts_per_nm) * torque + out.k_emf * rate;
    return out;
  }

  /// Validates the parameters, then precomputes into `out` and checks that every derived
  /// constant is representable: finite, and not flushed to 0 when its factors are not 0 (an
  /// extreme but valid mass, stiffness or motor constant can overflow or underflow them).
  /// On failure `out` is unchanged and the Status names the parameter or the quantity.
  static constexpr Status make(const Parameters<Scalar>& p, Model& out) noexcept {
    const Status valid = validate(p);
    if (!valid.ok()) return valid;
    const Model md = from(p);
    // One test for the usual case: v * 0 is 0 for finite v, NaN for infinite v; a flushed
    // constant is caught by the products below. The rare failure is named out of line.
    const Scalar probe = (md.mgh + md.inv_Ks + md.alpha_per_sin + md.alpha_per_yddot + md.k_emf +
                          md.amps_per_nm + md.volts_per_nm) *
                         Scalar(0);
    const bool gravity = p.g != Scalar(0) && p.h != Scalar(0);
    if (!(probe == Scalar(0)) || (gravity && (md.mgh == Scalar(0) || md.alpha_per_sin == Scalar(0))) ||
        md.inv_Ks == Scalar(0) || md.alpha_per_yddot == Scalar(0) || md.k_emf == Scalar(0) ||
        md.amps_per_nm == Scalar(0) || md.volts_per_nm == Scalar(0))
      return {out_of_range(md, gravity)};
    out = md;
    return {};
  }

  /// Which derived constant of make() is out of range (the rare path, out of line).
  [[gnu::cold, gnu::noinline]] static constexpr Result out_of_range(const Model& md, bool gravity) noexcept {
    if (!std::isfinite(md.mgh) || (gravity && md.mgh == Scalar(0))) return Result::GravityTorqueOutOfRange;
    if (!std::isfinite(md.inv_Ks) || md.inv_Ks == Scalar(0)) return Result::ComplianceOutOfRange;
    if (!std::isfinite(md.k_emf) || !std::isfinite(md.amps_per_nm) || md.k_emf == Scalar(0) ||
        md.amps_per_nm == Scalar(0))
      return Result::MotorGainOutOfRange;
    if (!std::isfinite(md.volts_per_nm) || md.volts_per_nm == Scalar(0)) return Result::VoltageGainOutOfRange;
    return Result::DeflectionGainOutOfRange;
  }

  /// States and inputs from the flat output's jet (defined in inverse.hpp).
  void inverse(const Flat& y, State& x) const noexcept;
  /// theta', whose sign switches the Coulomb term (one motor: j is ignored).
  static Scalar motor_rate(const State& x, int /*j*/) noexcept;
};

}  // namespace flatarm
