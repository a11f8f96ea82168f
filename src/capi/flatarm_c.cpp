// The C interface over flatarm::Generator<float> and <double>. The C structs mirror the C++
// ones member by member (checked below), and the caller's opaque block holds a Generator
// constructed in place: no allocation, no exceptions, no RTTI.
#include "flatarm/c/flatarm.h"

#include <new>

#include "c_blocks.hpp"
#include "flatarm/generator.hpp"

namespace {

using flatarm::Field;
using flatarm::Phase;
using flatarm::Result;
using flatarm::capi::CTypes;
using flatarm::capi::generator;

// The C enums are the C++ ones spelled in C: a cast converts between them.
// The planning results group the C++ ones (c_result below).
static_assert(FLATARM_PHASE_BEFORE == int(Phase::Before) && FLATARM_PHASE_MOVING == int(Phase::Moving) &&
              FLATARM_PHASE_AFTER == int(Phase::After) &&
              FLATARM_PHASE_INVALID_TIME == int(Phase::InvalidTime));
static_assert(FLATARM_PARAM_OK == int(Result::Ok) &&
              FLATARM_PARAM_NOT_FINITE == int(Result::ParameterNotFinite) &&
              FLATARM_PARAM_NOT_POSITIVE == int(Result::ParameterNotPositive) &&
              FLATARM_PARAM_NEGATIVE == int(Result::ParameterNegative) &&
              FLATARM_PARAM_NOT_EFFICIENCY == int(Result::ParameterNotEfficiency));
static_assert(FLATARM_FIELD_M == int(Field::m) && FLATARM_FIELD_KS == int(Field::Ks) &&
              FLATARM_FIELD_H == int(Field::h) && FLATARM_FIELD_KM == int(Field::Km) &&
              FLATARM_FIELD_KG == int(Field::Kg) && FLATARM_FIELD_JH == int(Field::Jh) &&
              FLATARM_FIELD_JL == int(Field::JL) && FLATARM_FIELD_RM == int(Field::Rm) &&
              FLATARM_FIELD_B == int(Field::b) && FLATARM_FIELD_FC == int(Field::fc) &&
              FLATARM_FIELD_G == int(Field::g) && FLATARM_FIELD_ETA_G == int(Field::eta_g) &&
              FLATARM_FIELD_ETA_M == int(Field::eta_m) && FLATARM_FIELD_VMAX == int(Field::vmax) &&
              FLATARM_FIELD_IMAX == int(Field::imax) && FLATARM_FIELD_NONE == int(Field::none));
// A parameter added to flatarm::Parameters must be added to the C structs too.
static_assert(sizeof(flatarm_params_f) == flatarm::kFieldCount * sizeof(float));
static_assert(sizeof(flatarm_params_d) == flatarm::kFieldCount * sizeof(double));
static_assert(FLATARM_BOUNDARY_SIZE == flatarm::Generator<float>::Polynomial::kOrder + 1);
static_assert(FLATARM_JET_SIZE == flatarm::kJetOrder + 1);

// Member by member from the field table (field.hpp): a field added there is mapped here.
// The C structs keep vmax and imax beside the physics (one struct per precision, as in C++'s
// ParameterSet), so the C ABI is unchanged.
template <class S, class C>
flatarm::ParameterSet<S> to_cpp(const C& c) noexcept {
  flatarm::ParameterSet<S> p;
#define FLATARM_TO_CPP(name, def, unit, text, rule) p.arm.name = c.name;
  FLATARM_PARAMETER_FIELDS(FLATARM_TO_CPP)
#undef FLATARM_TO_CPP
#define FLATARM_TO_CPP(name, def, unit, text, rule) p.amplifier.name = c.name;
  FLATARM_AMPLIFIER_FIELDS(FLATARM_TO_CPP)
#undef FLATARM_TO_CPP
  return p;
}

template <class S, class C>
void to_c(const flatarm::ParameterSet<S>& p, C& c) noexcept {
#define FLATARM_TO_C(name, def, unit, text, rule) c.name = p.arm.name;
  FLATARM_PARAMETER_FIELDS(FLATARM_TO_C)
#undef FLATARM_TO_C
#define FLATARM_TO_C(name, def, unit, text, rule) c.name = p.amplifier.name;
  FLATARM_AMPLIFIER_FIELDS(FLATARM_TO_C)
#undef FLATARM_TO_C
}

flatarm_result c_result(flatarm::Status st) noexcept {
  if (flatarm::is_parameter_error(st.result)) return FLATARM_INVALID_PARAMETER;
  if (flatarm::is_range_error(st.result)) return FLATARM_OUT_OF_RANGE;
  switch (st.result) {
    case Result::Ok: return FLATARM_OK;
    case Result::NonFiniteTime: return FLATARM_NONFINITE_TIME;
    case Result::EmptyInterval: return FLATARM_EMPTY_INTERVAL;
    default: return FLATARM_NONFINITE_BOUNDARY;  // the only other result of Generator::plan
  }
}

void report(flatarm_param_check* bad, flatarm::Status st) noexcept {
  if (bad == nullptr) return;
  const bool param = flatarm::is_parameter_error(st.result);
  bad->field = param ? static_cast<flatarm_field>(st.field) : FLATARM_FIELD_NONE;
  bad->error = param ? static_cast<flatarm_param_error>(st.result) : FLATARM_PARAM_OK;
}

template <class S>
flatarm_result validate(const typename CTypes<S>::Params* p, flatarm_param_check* bad) noexcept {
  report(bad, {});
  if (p == nullptr) return FLATARM_NULL_ARGUMENT;
  const flatarm::Status check = flatarm::validate(to_cpp<S>(*p));
  report(bad, check);
  return c_result(check);
}

template <class S>
flatarm_result plan(typename CTypes<S>::Gen* gen, const typename CTypes<S>::Params* p, const S* from,
                    const S* to, S t1, S t2, flatarm_param_check* bad) noexcept {
  report(bad, {});
  if (gen == nullptr || p == nullptr || from == nullptr || to == nullptr) return FLATARM_NULL_ARGUMENT;
  typename flatarm::Generator<S>::Boundary lo{}, hi{};
  for (int r = 0; r < FLATARM_BOUNDARY_SIZE; ++r) {
    lo[r] = from[r];
    hi[r] = to[r];
  }
  const flatarm::ParameterSet<S> set = to_cpp<S>(*p);
  // The generator does not use vmax/imax, but the C struct carries them: they must be valid too
  // (checked first, so that the generator is untouched when they are not).
  flatarm::Status st = flatarm::validate(set.amplifier);
  if (st.ok()) st = generator<S>(gen).plan(set.arm, lo, hi, t1, t2);
  report(bad, st);
  return c_result(st);
}

template <class S>
flatarm_result plan_rest_to_rest(typename CTypes<S>::Gen* gen, const typename CTypes<S>::Params* p, S y1,
                                 S y2, S t1, S t2, flatarm_param_check* bad) noexcept {
  const S from[FLATARM_BOUNDARY_SIZE] = {y1};
  const S to[FLATARM_BOUNDARY_SIZE] = {y2};
  return plan<S>(gen, p, from, to, t1, t2, bad);
}

// Generator::sample into a local that is not zeroed first (Sample has no default member
// initialisers; zeroing it would be a memset of 60 bytes per call, about 60 instructions on
// a Cortex-M4, a sixth of the sample), then copied member by member into the C struct.
template <class S>
flatarm_phase sample(const typename CTypes<S>::Gen* gen, S t, typename CTypes<S>::Values* out) noexcept {
  flatarm::Sample<S> s;  // written whole by sample()
  generator<S>(gen).sample(t, s);
  const flatarm::Jet<S>& y = s.y;
  const flatarm::MotionState<S>& x = s.x;
  const flatarm::Phase phase = s.phase;
  out->t = t;
  for (int r = 0; r < FLATARM_JET_SIZE; ++r) out->y[r] = y[r];
  out->theta = x.theta;
  out->theta_dot = x.theta_dot;
  out->alpha = x.alpha;
  out->alpha_dot = x.alpha_dot;
  out->theta_ddot = x.theta_ddot;
  out->alpha_ddot = x.alpha_ddot;
  out->torque = x.torque;
  out->current = x.current;
  out->voltage = x.voltage;
  out->phase = static_cast<flatarm_phase>(phase);
  return out->phase;
}

}  // namespace

extern "C" {

const char* flatarm_result_name(flatarm_result r) {
  switch (r) {
    case FLATARM_OK: return flatarm::describe(Result::Ok);
    case FLATARM_INVALID_PARAMETER: return "invalid parameter";
    case FLATARM_NONFINITE_BOUNDARY: return flatarm::describe(Result::NonFiniteBoundary);
    case FLATARM_NONFINITE_TIME: return flatarm::describe(Result::NonFiniteTime);
    case FLATARM_EMPTY_INTERVAL: return flatarm::describe(Result::EmptyInterval);
    case FLATARM_OUT_OF_RANGE: return "a quantity derived from the inputs is out of range";
    case FLATARM_NULL_ARGUMENT: return "null argument";
  }
  return "unknown result";
}
const char* flatarm_field_name(flatarm_field f) { return flatarm::field_name(static_cast<Field>(f)); }
const char* flatarm_param_error_name(flatarm_param_error e) {
  return flatarm::describe(static_cast<Result>(e));
}

void flatarm_params_default_f(flatarm_params_f* p) {
  if (p != nullptr) to_c(flatarm::ParameterSet<float>{}, *p);
}
flatarm_result flatarm_params_validate_f(const flatarm_params_f* p, flatarm_param_check* bad) {
  return validate<float>(p, bad);
}
void flatarm_generator_init_f(flatarm_generator_f* gen) {
  if (gen != nullptr) ::new (static_cast<void*>(gen->storage_)) flatarm::Generator<float>();
}
flatarm_result flatarm_plan_f(flatarm_generator_f* gen, const flatarm_params_f* p, const float from[],
                              const float to[], float t1, float t2, flatarm_param_check* bad) {
  return plan<float>(gen, p, from, to, t1, t2, bad);
}
flatarm_result flatarm_plan_rest_to_rest_f(flatarm_generator_f* gen, const flatarm_params_f* p, float y1,
                                           float y2, float t1, float t2, flatarm_param_check* bad) {
  return plan_rest_to_rest<float>(gen, p, y1, y2, t1, t2, bad);
}
flatarm_phase flatarm_sample_f(const flatarm_generator_f* gen, float t, flatarm_values_f* out) {
  return sample<float>(gen, t, out);
}

void flatarm_params_default_d(flatarm_params_d* p) {
  if (p != nullptr) to_c(flatarm::ParameterSet<double>{}, *p);
}
flatarm_result flatarm_params_validate_d(const flatarm_params_d* p, flatarm_param_check* bad) {
  return validate<double>(p, bad);
}
void flatarm_generator_init_d(flatarm_generator_d* gen) {
  if (gen != nullptr) ::new (static_cast<void*>(gen->storage_)) flatarm::Generator<double>();
}
flatarm_result flatarm_plan_d(flatarm_generator_d* gen, const flatarm_params_d* p, const double from[],
                              const double to[], double t1, double t2, flatarm_param_check* bad) {
  return plan<double>(gen, p, from, to, t1, t2, bad);
}
flatarm_result flatarm_plan_rest_to_rest_d(flatarm_generator_d* gen, const flatarm_params_d* p, double y1,
                                           double y2, double t1, double t2, flatarm_param_check* bad) {
  return plan_rest_to_rest<double>(gen, p, y1, y2, t1, t2, bad);
}
flatarm_phase flatarm_sample_d(const flatarm_generator_d* gen, double t, flatarm_values_d* out) {
  return sample<double>(gen, t, out);
}

}  // extern "C"
