#pragma once
/// @file field.hpp
/// The parameter field table: every parameter is spelled once, here. The struct members
/// (parameters.hpp: Parameters, Amplifier), the Field enum, the names (the TOML keys and
/// `--set` keys), the units, the descriptions and the validation rules all expand from it.
/// @see Table 1 of Markus, "Flatness based Feed-forward Control of a Flexible Robot Arm under
///      Gravity and Joint Friction" (the defaults).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

/// X(name, default, unit, description, rule): the physical parameters (Parameters), in the
/// order of the C structs and of `flatarm params`.
#define FLATARM_PARAMETER_FIELDS(X)                                     \
  X(m, 0.403, "kg", "link mass", Positive)                              \
  X(Ks, 1.61, "N m/rad", "joint stiffness", Positive)                   \
  X(h, 0.06, "m", "height of the link's centre of mass", Finite)        \
  X(Km, 0.00767, "V s/rad", "motor constant", Positive)                 \
  X(Kg, 70, "-", "gear ratio", Positive)                                \
  X(Jh, 0.0021, "kg m^2", "hub inertia", Positive)                      \
  X(JL, 0.0059, "kg m^2", "link inertia", Positive)                     \
  X(Rm, 2.6, "ohm", "motor resistance", Positive)                       \
  X(b, 0.175, "N m s/rad", "viscous friction coefficient", NonNegative) \
  X(fc, 1.734, "N m", "Coulomb friction coefficient", NonNegative)      \
  X(g, -9.81, "m/s^2", "gravity (negative: y = 0 hangs down)", Finite)  \
  X(eta_g, 1, "-", "gearbox efficiency", Efficiency)                    \
  X(eta_m, 1, "-", "motor efficiency", Efficiency)

/// The amplifier's limits (Amplifier; Quanser UPM-1503): not physics, but read from the same
/// files and keys, so they share the table.
#define FLATARM_AMPLIFIER_FIELDS(X)                     \
  X(vmax, 15, "V", "amplifier voltage limit", Positive) \
  X(imax, 3, "A", "amplifier current limit", Positive)

namespace flatarm {

#define FLATARM_FIELD_ENUM(name, def, unit, text, rule) name,
/// Names every field, physical parameters first, then the amplifier's.
enum class Field : std::uint8_t {
  FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_ENUM) FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_ENUM) none
};
#undef FLATARM_FIELD_ENUM

inline constexpr std::size_t kFieldCount = static_cast<std::size_t>(Field::none);
/// Fields [0, kParameterCount) are Parameters' members, the rest Amplifier's.
inline constexpr std::size_t kParameterCount = static_cast<std::size_t>(Field::vmax);

/// What is required of a field's value (besides being finite).
enum class Rule : std::uint8_t { Finite, Positive, NonNegative, Efficiency };

struct FieldInfo {
  Field field;
  const char* name;
  const char* unit;
  const char* description;
  Rule rule;
  double default_value;  ///< Table 1 (the amplifier: UPM-1503)
};

#define FLATARM_FIELD_INFO(name, def, unit, text, rule) {Field::name, #name, unit, text, Rule::rule, def},
inline constexpr std::array<FieldInfo, kFieldCount> kFields{
    {FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_INFO) FLATARM_AMPLIFIER_FIELDS(FLATARM_FIELD_INFO)}};
#undef FLATARM_FIELD_INFO

constexpr bool is_amplifier_field(Field f) noexcept {
  return static_cast<std::size_t>(f) >= kParameterCount && f != Field::none;
}

constexpr const char* field_name(Field f) noexcept {
  return f == Field::none ? "none" : kFields[static_cast<std::size_t>(f)].name;
}

/// Field by its name; Field::none when there is no such parameter.
constexpr Field field_from_name(std::string_view name) noexcept {
  for (const auto& info : kFields)
    if (name == info.name) return info.field;
  return Field::none;
}

/// The requirement of a rule, as the messages word it ("must be > 0").
constexpr const char* describe(Rule rule) noexcept {
  switch (rule) {
    case Rule::Finite: return "must be finite";
    case Rule::Positive: return "must be > 0";
    case Rule::NonNegative: return "must be >= 0";
    case Rule::Efficiency: return "must be in (0, 1]";
  }
  return "invalid";
}

}  // namespace flatarm
