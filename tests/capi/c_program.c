/* The C header used from C (C99, pedantic): plans the paper's move and checks the midpoint and
 * the rejection of an empty interval. Exits 0 when all holds. */
#include <math.h>
#include <stddef.h>

#include "flatarm/c/flatarm.h"

int main(void) {
  flatarm_generator_f gen;
  flatarm_params_f p;
  flatarm_values_f v;
  flatarm_param_check bad;
  flatarm_params_default_f(&p);
  flatarm_generator_init_f(&gen);
  if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, NULL) != FLATARM_OK) return 1;
  if (flatarm_sample_f(&gen, 0.5f, &v) != FLATARM_PHASE_MOVING) return 2;
  if (fabsf(v.y[0] - 0.03f) > 1e-8f || !(v.voltage > 8.4f)) return 3;
  if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 1.0f, 1.0f, NULL) != FLATARM_EMPTY_INTERVAL)
    return 4;
  p.Ks = -1.0f;
  if (flatarm_plan_rest_to_rest_f(&gen, &p, 0.0f, 0.06f, 0.0f, 1.0f, &bad) != FLATARM_INVALID_PARAMETER)
    return 5;
  if (bad.field != FLATARM_FIELD_KS || bad.error != FLATARM_PARAM_NOT_POSITIVE) return 6;
  return 0;
}
