/* @file flatarm/c/flatarm.h
 * C interface to the flatarm feed-forward generator, for firmware written in C.
 *
 * The generator state is a fixed-size block the caller allocates (static, stack or inside
 * its own struct); nothing is allocated, nothing throws, nothing prints. Every call that can
 * fail returns a flatarm_result; every output goes into a caller-owned struct.
 *
 *   static flatarm_generator_f gen;
 *   flatarm_params_f p;
 *   flatarm_params_default_f(&p);                         // the paper's Table 1
 *   flatarm_generator_init_f(&gen);
 *   if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, NULL) != FLATARM_OK) ...
 *   flatarm_values_f s;                                   // once per control cycle:
 *   flatarm_sample_f(&gen, t, &s);  ...  s.voltage ...
 *
 * The _d functions are the same in double. The numbers are those of flatarm::Generator<float>
 * (resp. <double>) with N = 4 boundary derivatives; see include/flatarm/generator.hpp.
 */
#ifndef FLATARM_C_FLATARM_H
#define FLATARM_C_FLATARM_H

#ifdef __cplusplus
extern "C" {
#endif
/* A C header: typedef, not using. NOLINTBEGIN(modernize-use-using) */

/* Boundary conditions per end of a move: y, y', y'', y''', y''''. */
#define FLATARM_BOUNDARY_SIZE 5
/* The flat output and its derivatives up to order 4 in a sample. */
#define FLATARM_JET_SIZE 5

/* The planning results of flatarm::Result, grouped, plus FLATARM_NULL_ARGUMENT (C only). */
typedef enum flatarm_result {
  FLATARM_OK = 0,
  FLATARM_INVALID_PARAMETER = 1,  /* see flatarm_param_check */
  FLATARM_NONFINITE_BOUNDARY = 2, /* a boundary condition is NaN or infinite */
  FLATARM_NONFINITE_TIME = 3,     /* t1 or t2 is NaN or infinite */
  FLATARM_EMPTY_INTERVAL = 4,     /* t2 <= t1 */
  FLATARM_OUT_OF_RANGE = 5,       /* valid inputs, but a derived quantity (m g h, 1/Ks, the motor
                                     gains, the polynomial, the voltage) overflows or underflows */
  FLATARM_NULL_ARGUMENT = 100     /* a required pointer is NULL */
} flatarm_result;

/* Mirrors flatarm::Phase: where t lies relative to [t1, t2]. */
typedef enum flatarm_phase {
  FLATARM_PHASE_BEFORE = 0,      /* t < t1: the start jet is held */
  FLATARM_PHASE_MOVING = 1,      /* t1 <= t <= t2 */
  FLATARM_PHASE_AFTER = 2,       /* t > t2: the end jet is held */
  FLATARM_PHASE_INVALID_TIME = 3 /* t is NaN or infinite: the start jet, nothing else trusted */
} flatarm_phase;

/* Mirrors flatarm::Field, in the order of the members of flatarm_params_f. */
typedef enum flatarm_field {
  FLATARM_FIELD_M = 0,
  FLATARM_FIELD_KS,
  FLATARM_FIELD_H,
  FLATARM_FIELD_KM,
  FLATARM_FIELD_KG,
  FLATARM_FIELD_JH,
  FLATARM_FIELD_JL,
  FLATARM_FIELD_RM,
  FLATARM_FIELD_B,
  FLATARM_FIELD_FC,
  FLATARM_FIELD_G,
  FLATARM_FIELD_ETA_G,
  FLATARM_FIELD_ETA_M,
  FLATARM_FIELD_VMAX,
  FLATARM_FIELD_IMAX,
  FLATARM_FIELD_NONE
} flatarm_field;

/* The parameter results of flatarm::Result (same values: FLATARM_PARAM_NOT_FINITE is
   flatarm::Result::ParameterNotFinite, ...). */
typedef enum flatarm_param_error {
  FLATARM_PARAM_OK = 0,
  FLATARM_PARAM_NOT_FINITE,
  FLATARM_PARAM_NOT_POSITIVE,
  FLATARM_PARAM_NEGATIVE,
  FLATARM_PARAM_NOT_EFFICIENCY
} flatarm_param_error;

/* The first invalid parameter when planning returns FLATARM_INVALID_PARAMETER. */
typedef struct flatarm_param_check {
  flatarm_field field;
  flatarm_param_error error;
} flatarm_param_check;

/* Physical parameters, SI units; the same members as flatarm::Parameters. */
typedef struct flatarm_params_f {
  float m, Ks, h, Km, Kg, Jh, JL, Rm, b, fc, g, eta_g, eta_m, vmax, imax;
} flatarm_params_f;

typedef struct flatarm_params_d {
  double m, Ks, h, Km, Kg, Jh, JL, Rm, b, fc, g, eta_g, eta_m, vmax, imax;
} flatarm_params_d;

/* One sample: flatarm::Sample flattened (y = theta + alpha and derivatives; states; inputs). */
typedef struct flatarm_values_f {
  float t;
  float y[FLATARM_JET_SIZE];
  float theta, theta_dot, alpha, alpha_dot, theta_ddot, alpha_ddot;
  float torque;  /* motor-side torque [N m] */
  float current; /* armature current [A] */
  float voltage; /* motor voltage [V]: the feed-forward input */
  flatarm_phase phase;
} flatarm_values_f;

typedef struct flatarm_values_d {
  double t;
  double y[FLATARM_JET_SIZE];
  double theta, theta_dot, alpha, alpha_dot, theta_ddot, alpha_ddot;
  double torque, current, voltage;
  flatarm_phase phase;
} flatarm_values_d;

/* Opaque generator state. The implementation checks at compile time that the C++ generator
 * fits and that the alignment of the scalar is enough. */
#define FLATARM_GENERATOR_WORDS 152
typedef struct flatarm_generator_f {
  float storage_[FLATARM_GENERATOR_WORDS];
} flatarm_generator_f;
typedef struct flatarm_generator_d {
  double storage_[FLATARM_GENERATOR_WORDS];
} flatarm_generator_d;

/* Text for codes (static storage). */
const char* flatarm_result_name(flatarm_result r);
const char* flatarm_field_name(flatarm_field f);
const char* flatarm_param_error_name(flatarm_param_error e);

/* Writes the paper's Table 1. */
void flatarm_params_default_f(flatarm_params_f* p);
/* FLATARM_OK, or FLATARM_INVALID_PARAMETER with the first bad field in *bad (bad may be NULL). */
flatarm_result flatarm_params_validate_f(const flatarm_params_f* p, flatarm_param_check* bad);

/* Must be called once before any other use of gen: a generator at rest at y = 0. */
void flatarm_generator_init_f(flatarm_generator_f* gen);

/* Plans a move meeting from[] at t1 and to[] at t2 (each FLATARM_BOUNDARY_SIZE values).
 * On failure gen is unchanged; bad (may be NULL) names the bad parameter. */
flatarm_result flatarm_plan_f(flatarm_generator_f* gen, const flatarm_params_f* p,
                              const float from[FLATARM_BOUNDARY_SIZE], const float to[FLATARM_BOUNDARY_SIZE],
                              float t1, float t2, flatarm_param_check* bad);
/* Rest-to-rest move from y1 at t1 to y2 at t2. */
flatarm_result flatarm_plan_rest_to_rest_f(flatarm_generator_f* gen, const flatarm_params_f* p, float y1,
                                           float y2, float t1, float t2, flatarm_param_check* bad);

/* The feed-forward at time t, written into *out; returns out->phase. The per-cycle call:
 * no argument checks beyond t (gen and out must be valid, gen initialised). */
flatarm_phase flatarm_sample_f(const flatarm_generator_f* gen, float t, flatarm_values_f* out);

/* The same in double. */
void flatarm_params_default_d(flatarm_params_d* p);
flatarm_result flatarm_params_validate_d(const flatarm_params_d* p, flatarm_param_check* bad);
void flatarm_generator_init_d(flatarm_generator_d* gen);
flatarm_result flatarm_plan_d(flatarm_generator_d* gen, const flatarm_params_d* p,
                              const double from[FLATARM_BOUNDARY_SIZE],
                              const double to[FLATARM_BOUNDARY_SIZE], double t1, double t2,
                              flatarm_param_check* bad);
flatarm_result flatarm_plan_rest_to_rest_d(flatarm_generator_d* gen, const flatarm_params_d* p, double y1,
                                           double y2, double t1, double t2, flatarm_param_check* bad);
flatarm_phase flatarm_sample_d(const flatarm_generator_d* gen, double t, flatarm_values_d* out);

/* NOLINTEND(modernize-use-using) */
#ifdef __cplusplus
}
#endif

#endif /* FLATARM_C_FLATARM_H */
