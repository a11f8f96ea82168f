/* The paper's move, 0 -> 0.06 rad in 1 s, as a controller runs it: planned once in float through
 * the C API, then sampled once per 1 ms control cycle. Prints every 100th cycle and checks every
 * sample against Eq. (17) and the link equation, evaluated here independently in double.
 * Exit status 0 when every sample agrees. */
#include <math.h>
#include <stdio.h>

#include "flatarm/c/flatarm.h"

static flatarm_generator_f gen; /* caller-owned state: no heap */

int main(void) {
  flatarm_params_f p;
  flatarm_param_check bad;
  flatarm_values_f v;
  double max_y = 0.0, max_alpha = 0.0;
  int k;
  flatarm_params_default_f(&p); /* the paper's Table 1 */
  flatarm_generator_init_f(&gen);
  if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, &bad) != FLATARM_OK) {
    fprintf(stderr, "move: %s %s\n", flatarm_field_name(bad.field), flatarm_param_error_name(bad.error));
    return 1;
  }
  printf("%5s %12s %12s %12s %9s\n", "t", "y", "theta", "alpha", "voltage");
  for (k = 0; k <= 1000; ++k) { /* one control cycle */
    const float t = (float)k / 1000.0f;
    const double s = t;
    /* Eq. (17) and its second derivative; alpha from JL y'' + Ks alpha - m g h sin y = 0. */
    const double y = 0.06 * pow(s, 5) * (126 + s * (-420 + s * (540 + s * (-315 + s * 70))));
    const double y2 = 0.06 * pow(s, 3) * (2520 + s * (-12600 + s * (22680 + s * (-17640 + s * 5040))));
    const double alpha = ((double)p.m * p.g * p.h * sin(y) - (double)p.JL * y2) / p.Ks;
    flatarm_sample_f(&gen, t, &v);
    if (fabs(v.y[0] - y) > max_y) max_y = fabs(v.y[0] - y);
    if (fabs(v.alpha - alpha) > max_alpha) max_alpha = fabs(v.alpha - alpha);
    if (k % 100 == 0) printf("%5.2f %12.6e %12.6e %12.6e %9.4f\n", t, v.y[0], v.theta, v.alpha, v.voltage);
  }
  /* float: 24-bit significand, so about 1e-8 rad at 0.06 rad. */
  printf("move: 1001 samples, max |y - Eq. 17| = %.2g rad, max |alpha - link eq.| = %.2g rad %s\n", max_y,
         max_alpha, max_y < 1e-7 && max_alpha < 1e-7 ? "ok" : "WRONG");
  return max_y < 1e-7 && max_alpha < 1e-7 ? 0 : 1;
}
