#pragma once
/// @file parameters.hpp
/// Physical parameters of the vertical flexible-joint arm and their validation.
/// @see Table 1 of Markus, "Flatness based Feed-forward Control of a Flexible Robot Arm under
///      Gravity and Joint Friction" (shared/reference/markus-flatness-flexible-arm.md).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace flatarm {

/// Immutable physical parameters, SI units. The defaults are the paper's Table 1 (Quanser
/// rotary flexible joint), including g = -9.81 as printed, so y = 0 hangs down.
template <class Scalar>
struct Parameters {
  Scalar m{Scalar(0.403)};     ///< link mass [kg]
  Scalar Ks{Scalar(1.61)};     ///< joint stiffness [N m/rad]
  Scalar h{Scalar(0.06)};      ///< height of the link's centre of mass [m]
  Scalar Km{Scalar(0.00767)};  ///< motor (torque = back-emf) constant [N m/A = V s/rad]
  Scalar Kg{Scalar(70)};       ///< gear ratio [-]
  Scalar Jh{Scalar(0.0021)};   ///< hub (motor side) inertia [kg m^2]
  Scalar JL{Scalar(0.0059)};   ///< link (load) inertia [kg m^2]
  Scalar Rm{Scalar(2.6)};      ///< armature resistance [ohm]
  Scalar b{Scalar(0.175)};     ///< viscous friction at the motor joint [N m s/rad]
  Scalar fc{Scalar(1.734)};    ///< Coulomb friction at the motor joint [N m]
  Scalar g{Scalar(-9.81)};     ///< gravity [m/s^2], sign as printed in Table 1
  Scalar eta_g{Scalar(1)};     ///< gearbox efficiency (0, 1]; 1 keeps the paper's numbers
  Scalar eta_m{Scalar(1)};     ///< motor efficiency (0, 1]; 1 keeps the paper's numbers
  Scalar vmax{Scalar(15)};  ///< amplifier voltage limit [V] (Quanser UPM-1503); used by limit-aware planning
  Scalar imax{Scalar(3)};   ///< amplifier current limit [A] (Quanser UPM-1503); used by limit-aware planning

  /// The paper's Table 1.
  static constexpr Parameters table1() noexcept { return Parameters{}; }

  template <class Other>
  constexpr Parameters<Other> cast() const noexcept {
    return {Other(m), Other(Ks), Other(h), Other(Km),    Other(Kg),    Other(Jh),   Other(JL),  Other(Rm),
            Other(b), Other(fc), Other(g), Other(eta_g), Other(eta_m), Other(vmax), Other(imax)};
  }
};

/// Names every parameter, in declaration order; the names are the TOML keys.
enum class Field : std::uint8_t { m, Ks, h, Km, Kg, Jh, JL, Rm, b, fc, g, eta_g, eta_m, vmax, imax, none };

inline constexpr std::size_t kFieldCount = static_cast<std::size_t>(Field::none);

/// What is required of each field.
enum class Rule : std::uint8_t { Finite, Positive, NonNegative, Efficiency };

struct FieldInfo {
  Field field;
  const char* name;
  const char* unit;
  const char* description;
  Rule rule;
};

inline constexpr std::array<FieldInfo, kFieldCount> kFields{{
    {Field::m, "m", "kg", "link mass", Rule::Positive},
    {Field::Ks, "Ks", "N m/rad", "joint stiffness", Rule::Positive},
    {Field::h, "h", "m", "height of the link's centre of mass", Rule::Finite},
    {Field::Km, "Km", "V s/rad", "motor constant", Rule::Positive},
    {Field::Kg, "Kg", "-", "gear ratio", Rule::Positive},
    {Field::Jh, "Jh", "kg m^2", "hub inertia", Rule::Positive},
    {Field::JL, "JL", "kg m^2", "link inertia", Rule::Positive},
    {Field::Rm, "Rm", "ohm", "motor resistance", Rule::Positive},
    {Field::b, "b", "N m s/rad", "viscous friction coefficient", Rule::NonNegative},
    {Field::fc, "fc", "N m", "Coulomb friction coefficient", Rule::NonNegative},
    {Field::g, "g", "m/s^2", "gravity (negative: y = 0 hangs down)", Rule::Finite},
    {Field::eta_g, "eta_g", "-", "gearbox efficiency", Rule::Efficiency},
    {Field::eta_m, "eta_m", "-", "motor efficiency", Rule::Efficiency},
    {Field::vmax, "vmax", "V", "amplifier voltage limit", Rule::Positive},
    {Field::imax, "imax", "A", "amplifier current limit", Rule::Positive},
}};

constexpr const char* field_name(Field f) noexcept {
  return f == Field::none ? "none" : kFields[static_cast<std::size_t>(f)].name;
}

/// Field by its name; Field::none when there is no such parameter.
constexpr Field field_from_name(std::string_view name) noexcept {
  for (const auto& info : kFields)
    if (name == info.name) return info.field;
  return Field::none;
}

template <class Scalar>
constexpr Scalar& field_ref(Parameters<Scalar>& p, Field f) noexcept {
  switch (f) {
    case Field::m: return p.m;
    case Field::Ks: return p.Ks;
    case Field::h: return p.h;
    case Field::Km: return p.Km;
    case Field::Kg: return p.Kg;
    case Field::Jh: return p.Jh;
    case Field::JL: return p.JL;
    case Field::Rm: return p.Rm;
    case Field::b: return p.b;
    case Field::fc: return p.fc;
    case Field::g: return p.g;
    case Field::eta_g: return p.eta_g;
    case Field::eta_m: return p.eta_m;
    case Field::vmax: return p.vmax;
    case Field::imax: return p.imax;
    case Field::none: break;
  }
  return p.m;  // unreachable for valid fields
}

template <class Scalar>
constexpr Scalar field_value(const Parameters<Scalar>& p, Field f) noexcept {
  // const_cast only to share field_ref's switch; nothing is written.
  return field_ref(const_cast<Parameters<Scalar>&>(p), f);
}

/// Why a parameter is invalid.
enum class ParamError : std::uint8_t { None = 0, NotFinite, NotPositive, Negative, NotEfficiency };

constexpr const char* describe(ParamError e) noexcept {
  switch (e) {
    case ParamError::None: return "ok";
    case ParamError::NotFinite: return "must be finite";
    case ParamError::NotPositive: return "must be > 0";
    case ParamError::Negative: return "must be >= 0";
    case ParamError::NotEfficiency: return "must be in (0, 1]";
  }
  return "invalid";
}

/// The first invalid field, or {Field::none, ParamError::None}.
struct ParamCheck {
  Field field{Field::none};
  ParamError error{ParamError::None};
  constexpr bool ok() const noexcept { return error == ParamError::None; }
};

template <class Scalar>
inline ParamError check_value(Rule rule, Scalar v) noexcept {
  if (!std::isfinite(v)) return ParamError::NotFinite;
  switch (rule) {
    case Rule::Finite: return ParamError::None;
    case Rule::Positive: return v > Scalar(0) ? ParamError::None : ParamError::NotPositive;
    case Rule::NonNegative: return v >= Scalar(0) ? ParamError::None : ParamError::Negative;
    case Rule::Efficiency:
      return (v > Scalar(0) && v <= Scalar(1)) ? ParamError::None : ParamError::NotEfficiency;
  }
  return ParamError::NotFinite;
}

/// Validates every field against its rule (non-finite values, non-positive masses, inertias,
/// stiffness, resistance, gear ratio and motor constant, negative friction, efficiencies
/// outside (0, 1]); reports the first bad one in declaration order.
template <class Scalar>
ParamCheck validate(const Parameters<Scalar>& p) noexcept {
  for (const auto& info : kFields) {
    const ParamError e = check_value(info.rule, field_value(p, info.field));
    if (e != ParamError::None) return {info.field, e};
  }
  return {};
}

}  // namespace flatarm
