#pragma once
/// @file parameters.hpp
/// Physical parameters of the vertical flexible-joint arm and their validation, expanded from
/// the field table (field.hpp): names, defaults, rules and the accessors are not spelled here.
/// @see Table 1 of Markus, "Flatness based Feed-forward Control of a Flexible Robot Arm under
///      Gravity and Joint Friction".

#include <cmath>
#include <limits>
#include <cstddef>

#include "flatarm/field.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// Immutable physical parameters, SI units. The defaults are the paper's Table 1 (Quanser
/// rotary flexible joint), including g = -9.81 as printed, so y = 0 hangs down.
/// Members, in order: m, Ks, h, Km, Kg, Jh, JL, Rm, b, fc, g, eta_g, eta_m (units and
/// meaning: kFields).
template <class Scalar>
struct Parameters {
#define FLATARM_FIELD_MEMBER(name, def, unit, text, rule) Scalar name{Scalar(def)};
  FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_MEMBER)

  /// The paper's Table 1.
  static constexpr Parameters table1() noexcept { return Parameters{}; }

  template <class Other>
  constexpr Parameters<Other> cast() const noexcept {
    Parameters<Other> out{};
#define FLATARM_FIELD_CAST(name, def, unit, text, rule) out.name = Other(name);
    FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_CAST)
    return out;
  }
};

/// The amplifier's limits, vmax [V] and imax [A] (defaults: Quanser UPM-1503): not physics,
/// so not Parameters; limit-aware planning takes them as Limits::amplifier().
template <class Scalar>
struct Amplifier {
  FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_MEMBER)

  template <class Other>
  constexpr Amplifier<Other> cast() const noexcept {
    Amplifier<Other> out{};
    FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_CAST)
    return out;
  }
};
#undef FLATARM_FIELD_MEMBER
#undef FLATARM_FIELD_CAST

/// Everything a parameter file (and the C structs) holds: every field of kFields.
template <class Scalar>
struct ParameterSet {
  Parameters<Scalar> arm{};
  Amplifier<Scalar> amplifier{};

  template <class Other>
  constexpr ParameterSet<Other> cast() const noexcept {
    return {arm.template cast<Other>(), amplifier.template cast<Other>()};
  }
};

#define FLATARM_FIELD_CASE(name, def, unit, text, rule) \
  case Field::name: return p.name;

/// The member a physical field names (an amplifier field or Field::none: m, never so used by
/// the library; see is_amplifier_field).
template <class Scalar>
constexpr Scalar& field_ref(Parameters<Scalar>& p, Field f) noexcept {
  switch (f) {
    FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_CASE)
    default: break;
  }
  return p.m;
}

/// The member an amplifier field names (any other field: vmax).
template <class Scalar>
constexpr Scalar& field_ref(Amplifier<Scalar>& p, Field f) noexcept {
  switch (f) {
    FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_CASE)
    default: break;
  }
  return p.vmax;
}
#undef FLATARM_FIELD_CASE

/// The member any field names.
template <class Scalar>
constexpr Scalar& field_ref(ParameterSet<Scalar>& s, Field f) noexcept {
  return is_amplifier_field(f) ? field_ref(s.amplifier, f) : field_ref(s.arm, f);
}

template <class T>
constexpr auto field_value(const T& p, Field f) noexcept {
  // const_cast only to share field_ref's switch; nothing is written.
  return field_ref(const_cast<T&>(p), f);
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

/// The first field of fields[begin, end) of `p` that breaks its rule, in table order.
template <class T>
constexpr Status validate_fields(const T& p, std::size_t begin, std::size_t end) noexcept {
  for (std::size_t i = begin; i < end; ++i) {
    const Result r = check_value(kFields[i].rule, field_value(p, kFields[i].field));
    if (r != Result::Ok) return {r, kFields[i].field, -1};
  }
  return {};
}

/// `rule` holds for v, without branches (NaN fails every comparison, infinity the bound).
template <Rule rule, class Scalar>
constexpr bool rule_holds(Scalar v) noexcept {
  constexpr Scalar big = std::numeric_limits<Scalar>::max();
  if constexpr (rule == Rule::Finite) return (v >= -big) & (v <= big);
  if constexpr (rule == Rule::Positive) return (v > Scalar(0)) & (v <= big);
  if constexpr (rule == Rule::NonNegative) return (v >= Scalar(0)) & (v <= big);
  if constexpr (rule == Rule::Efficiency) return (v > Scalar(0)) & (v <= Scalar(1));
  return false;
}

/// Every physical field holds its rule: one branch-free pass for the usual, valid case (the
/// field-by-field walk of validate_fields then only names a failure).
template <class Scalar>
constexpr bool all_rules_hold(const Parameters<Scalar>& p) noexcept {
#define FLATARM_FIELD_HOLDS(name, def, unit, text, rule) &rule_holds<Rule::rule>(p.name)
  return (true FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_HOLDS)) != 0;
#undef FLATARM_FIELD_HOLDS
}

/// Validates every field against its rule (non-finite values, non-positive masses, inertias,
/// stiffness, resistance, gear ratio and motor constant, negative friction, efficiencies
/// outside (0, 1]); reports the first bad one in table order, with its field. The quantities
/// derived from valid parameters are checked by Model::make (model.hpp).
template <class Scalar>
constexpr Status validate(const Parameters<Scalar>& p) noexcept {
  if (all_rules_hold(p)) return {};
  return validate_fields(p, 0, kParameterCount);
}

/// vmax and imax must be > 0.
template <class Scalar>
constexpr Status validate(const Amplifier<Scalar>& a) noexcept {
  return validate_fields(a, kParameterCount, kFieldCount);
}

template <class Scalar>
constexpr Status validate(const ParameterSet<Scalar>& s) noexcept {
  const Status st = validate(s.arm);
  return st.ok() ? validate(s.amplifier) : st;
}

}  // namespace flatarm
