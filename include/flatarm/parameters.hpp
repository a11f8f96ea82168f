#pragma once
/// @file parameters.hpp
/// Physical parameters of the vertical flexible-joint arm and their validation, expanded from
/// the field table (field.hpp): names, defaults, rules and the accessors are not spelled here.
/// @see Table 1 of Markus, "Flatness based Feed-forward Control of a Flexible Robot Arm under
///      Gravity and Joint Friction".

#include <cmath>
#include <cstddef>

#include "flatarm/field.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// Immutable physical parameters, SI units. The defaults are the paper's Table 1 (Quanser
/// rotary flexible joint), including g = -9.81 as printed, so y = 0 hangs down; vmax and imax
/// are the amplifier's (Quanser UPM-1503), used by limit-aware planning.
/// Members, in order: m, Ks, h, Km, Kg, Jh, JL, Rm, b, fc, g, eta_g, eta_m, vmax, imax
/// (units and meaning: kFields).
template <class Scalar>
struct Parameters {
#define FLATARM_FIELD_MEMBER(name, def, unit, text, rule) Scalar name{Scalar(def)};
  FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_MEMBER)
  FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_MEMBER)
#undef FLATARM_FIELD_MEMBER

  /// The paper's Table 1.
  static constexpr Parameters table1() noexcept { return Parameters{}; }

  template <class Other>
  constexpr Parameters<Other> cast() const noexcept {
    Parameters<Other> out{};
#define FLATARM_FIELD_CAST(name, def, unit, text, rule) out.name = Other(name);
    FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_CAST)
    FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_CAST)
#undef FLATARM_FIELD_CAST
    return out;
  }
};

/// The member a field names (Field::none: m, never used so by the library).
template <class Scalar>
constexpr Scalar& field_ref(Parameters<Scalar>& p, Field f) noexcept {
  switch (f) {
#define FLATARM_FIELD_CASE(name, def, unit, text, rule) \
  case Field::name: return p.name;
    FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_CASE)
    FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_CASE)
#undef FLATARM_FIELD_CASE
    case Field::none: break;
  }
  return p.m;
}

template <class Scalar>
constexpr Scalar field_value(const Parameters<Scalar>& p, Field f) noexcept {
  // const_cast only to share field_ref's switch; nothing is written.
  return field_ref(const_cast<Parameters<Scalar>&>(p), f);
}

/// Result::Ok, or why v breaks `rule` (a parameter result of status.hpp).
template <class Scalar>
constexpr Result check_value(Rule rule, Scalar v) noexcept {
  if (!std::isfinite(v)) return Result::ParameterNotFinite;
  switch (rule) {
    case Rule::Finite: return Result::Ok;
    case Rule::Positive: return v > Scalar(0) ? Result::Ok : Result::ParameterNotPositive;
    case Rule::NonNegative: return v >= Scalar(0) ? Result::Ok : Result::ParameterNegative;
    case Rule::Efficiency:
      return (v > Scalar(0) && v <= Scalar(1)) ? Result::Ok : Result::ParameterNotEfficiency;
  }
  return Result::ParameterNotFinite;
}

/// Validates every field against its rule (non-finite values, non-positive masses, inertias,
/// stiffness, resistance, gear ratio and motor constant, negative friction, efficiencies
/// outside (0, 1]); reports the first bad one in table order, with its field. The quantities
/// derived from valid parameters are checked by Model::make (model.hpp).
template <class Scalar>
constexpr Status validate(const Parameters<Scalar>& p) noexcept {
  for (const auto& info : kFields) {
    const Result r = check_value(info.rule, field_value(p, info.field));
    if (r != Result::Ok) return {r, info.field, -1};
  }
  return {};
}

}  // namespace flatarm
