/* @file flatarm/c/tracker.h
 * C interface to the closed-loop tracking controller (include/flatarm/tracker.hpp) and the
 * hold-aware sample (include/flatarm/hold.hpp), for firmware written in C.
 *
 * Once per control period T, at t_k = t1 + k T, with the two encoder angles read at t_k:
 *
 *   static flatarm_generator_f gen;       // planned as in flatarm/c/flatarm.h
 *   static flatarm_tracker_f trk;
 *   if (flatarm_tracker_init_f(&trk, &gen, NULL) != FLATARM_TRACKER_OK) ...  // default design
 *   flatarm_tracker_output_f u;
 *   flatarm_track_f(&trk, &gen, t_k, theta, alpha, &u);  ...  hold u.voltage until t_k + T
 *
 * Open loop, the value to hold over [t_k, t_k + T) is flatarm_sample_hold_f(&gen, t_k, T, &s)
 * (the sample at the period's midpoint), not flatarm_sample_f(&gen, t_k, &s).
 * The _d functions are the same in double. Nothing allocates, throws or prints.
 */
#ifndef FLATARM_C_TRACKER_H
#define FLATARM_C_TRACKER_H

#include "flatarm/c/flatarm.h"

#ifdef __cplusplus
extern "C" {
#endif
/* A C header: typedef, not using. NOLINTBEGIN(modernize-use-using) */

/* Mirrors flatarm::TrackerResult, plus FLATARM_TRACKER_NULL_ARGUMENT. */
typedef enum flatarm_tracker_result {
  FLATARM_TRACKER_OK = 0,
  FLATARM_TRACKER_INVALID_DESIGN = 1,   /* a design value is not finite or out of range */
  FLATARM_TRACKER_NOT_CONTROLLABLE = 2, /* no path from the voltage to y in the model */
  FLATARM_TRACKER_FILTER_DIVERGED = 3,  /* the observer design did not converge */
  FLATARM_TRACKER_NULL_ARGUMENT = 100
} flatarm_tracker_result;

/* Mirrors flatarm::TrackerDesign (units there); the fields not here (the filter's dead zone, the
 * hold's settling) take TrackerDesign's defaults. */
typedef struct flatarm_tracker_design_f {
  float rate;              /* control rate [Hz] */
  float poles[5];          /* closed-loop poles of the y error, s = -poles[i] [rad/s] */
  float counts_per_rev;    /* encoder resolution the observer assumes; 0: exact */
  float disturbance_noise; /* observer: disturbance random walk [N m/sqrt(s)] */
  float motor_noise;       /* observer: unmodelled motor torque [N m sqrt(s)] */
  float link_noise;        /* observer: unmodelled link torque [N m sqrt(s)] */
  float vmax;              /* amplifier limit [V] */
} flatarm_tracker_design_f;
typedef struct flatarm_tracker_design_d {
  double rate, poles[5], counts_per_rev, disturbance_noise, motor_noise, link_noise, vmax;
} flatarm_tracker_design_d;

/* One control cycle's result (flatarm::TrackerOutput). */
typedef struct flatarm_tracker_output_f {
  float voltage;     /* to hold over [t_k, t_k + T), within +-vmax */
  float feedforward; /* the hold-aware feed-forward part [V] */
  float feedback;    /* voltage - feedforward [V] */
  float error;       /* estimated y - y* at t_k [rad] */
  float disturbance; /* estimated motor-side disturbance torque [N m] */
  int saturated;     /* 1: the limit cut the voltage */
  int measured;      /* 0: theta or alpha was not finite; the feed-forward alone was output */
} flatarm_tracker_output_f;
typedef struct flatarm_tracker_output_d {
  double voltage, feedforward, feedback, error, disturbance;
  int saturated, measured;
} flatarm_tracker_output_d;

/* Opaque controller state (gains and estimates); checked at compile time to fit. */
#define FLATARM_TRACKER_WORDS 96
typedef struct flatarm_tracker_f {
  float storage_[FLATARM_TRACKER_WORDS];
} flatarm_tracker_f;
typedef struct flatarm_tracker_d {
  double storage_[FLATARM_TRACKER_WORDS];
} flatarm_tracker_d;

const char* flatarm_tracker_result_name(flatarm_tracker_result r);

/* The default design (TrackerDesign's defaults). */
void flatarm_tracker_design_default_f(flatarm_tracker_design_f* d);
/* Designs the gains for gen's model, linearized about the move's end, and resets the state
 * (the arm where the plan starts). design NULL: the default. Plan gen first. */
flatarm_tracker_result flatarm_tracker_init_f(flatarm_tracker_f* trk, const flatarm_generator_f* gen,
                                              const flatarm_tracker_design_f* design);
/* Zero error, disturbance and integral (before a new move on the same design). */
void flatarm_tracker_reset_f(flatarm_tracker_f* trk);
/* One cycle: the hold sample of gen over [t_k, t_k + T) and the voltage for it from the encoder
 * angles theta, alpha [rad] at t_k. Returns the sample's phase (FLATARM_PHASE_INVALID_TIME and
 * out->voltage = 0 on a NULL argument). */
flatarm_phase flatarm_track_f(flatarm_tracker_f* trk, const flatarm_generator_f* gen, float t_k, float theta,
                              float alpha, flatarm_tracker_output_f* out);
/* The open-loop value to hold over [t_k, t_k + period): the sample at the midpoint. */
flatarm_phase flatarm_sample_hold_f(const flatarm_generator_f* gen, float t_k, float period,
                                    flatarm_values_f* out);

void flatarm_tracker_design_default_d(flatarm_tracker_design_d* d);
flatarm_tracker_result flatarm_tracker_init_d(flatarm_tracker_d* trk, const flatarm_generator_d* gen,
                                              const flatarm_tracker_design_d* design);
void flatarm_tracker_reset_d(flatarm_tracker_d* trk);
flatarm_phase flatarm_track_d(flatarm_tracker_d* trk, const flatarm_generator_d* gen, double t_k,
                              double theta, double alpha, flatarm_tracker_output_d* out);
flatarm_phase flatarm_sample_hold_d(const flatarm_generator_d* gen, double t_k, double period,
                                    flatarm_values_d* out);

/* NOLINTEND(modernize-use-using) */
#ifdef __cplusplus
}
#endif

#endif /* FLATARM_C_TRACKER_H */
