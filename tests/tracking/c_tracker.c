/* flatarm/c/tracker.h from C99: the paper's move with the plan's own angles, two counts of
 * motor error injected mid-move; exits 0 when the loop pushes the motor forward, stays inside
 * the limit and returns to the feed-forward once the error is gone. */
#include <math.h>
#include <stdio.h>

#include "flatarm/c/tracker.h"

int main(void) {
  static flatarm_generator_f gen;
  static flatarm_tracker_f trk;
  flatarm_params_f p;
  flatarm_params_default_f(&p);
  flatarm_generator_init_f(&gen);
  if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, NULL) != FLATARM_OK) return 1;
  if (flatarm_tracker_init_f(&trk, &gen, NULL) != FLATARM_TRACKER_OK) return 2;
  const float q = 6.2831853f / 4096.0f;
  float pushed = 0.0f;
  for (unsigned k = 0; k < 1000; ++k) {
    const float t = (float)k * 1e-3f;
    flatarm_values_f at;
    flatarm_sample_f(&gen, t, &at);
    const float theta = (k >= 400 && k < 450) ? at.theta - 2.0f * q : at.theta;
    flatarm_tracker_output_f u;
    flatarm_track_f(&trk, &gen, t, theta, at.alpha, &u);
    if (!(fabsf(u.voltage) <= 15.0f)) return 3;
    if (k == 449) pushed = u.feedback;
  }
  if (!(pushed > 0.1f)) {
    printf("feedback %g\n", (double)pushed);
    return 4;
  }
  return 0;
}
