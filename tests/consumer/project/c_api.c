/* A user's C project: plans the paper's move with the installed C library (flatarm::c) and checks
 * every sample of a 1 kHz loop against Eq. (17) and the link equation, evaluated here
 * independently. */
#include <math.h>
#include <stdio.h>

#include "flatarm/c/flatarm.h"

int main(void) {
  static flatarm_generator_d gen;
  flatarm_params_d p;
  flatarm_values_d v;
  double max_y = 0.0, max_alpha = 0.0;
  int k, ok;
  flatarm_params_default_d(&p);
  flatarm_generator_init_d(&gen);
  if (flatarm_plan_rest_to_rest_d(&gen, &p, 0.0, 0.06, 0.0, 1.0, NULL) != FLATARM_OK) return 1;
  for (k = 0; k <= 1000; ++k) {
    const double t = k / 1000.0;
    /* Eq. (17): y = 0.06 (126 t^5 - 420 t^6 + 540 t^7 - 315 t^8 + 70 t^9), and its second derivative. */
    const double y = 0.06 * pow(t, 5) * (126 + t * (-420 + t * (540 + t * (-315 + t * 70))));
    const double y2 = 0.06 * pow(t, 3) * (2520 + t * (-12600 + t * (22680 + t * (-17640 + t * 5040))));
    /* Link equation JL y'' + Ks alpha - m g h sin(y) = 0. */
    const double alpha = (p.m * p.g * p.h * sin(y) - p.JL * y2) / p.Ks;
    flatarm_sample_d(&gen, t, &v);
    if (fabs(v.y[0] - y) > max_y) max_y = fabs(v.y[0] - y);
    if (fabs(v.alpha - alpha) > max_alpha) max_alpha = fabs(v.alpha - alpha);
  }
  ok = max_y < 1e-13 && max_alpha < 1e-13;
  printf("consumer_c: max |y - Eq. 17| = %.3g, max |alpha - link eq.| = %.3g rad %s\n", max_y, max_alpha,
         ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
