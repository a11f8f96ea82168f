/* The two-joint elastic chain of examples/robots/two_link.* in float: plan once, then one
 * sample per control cycle. A C interface over the header-only core (chain2_move.cpp). */
#ifndef FLATARM_FIRMWARE_CHAIN2_MOVE_H
#define FLATARM_FIRMWARE_CHAIN2_MOVE_H

#ifdef __cplusplus
extern "C" {
#endif

#define CHAIN2_JOINTS 2

/* Per joint: link angle q (the flat output), motor angle, deflection, motor torque, voltage. */
typedef struct {
  float q[CHAIN2_JOINTS];
  float theta[CHAIN2_JOINTS];
  float alpha[CHAIN2_JOINTS];
  float torque[CHAIN2_JOINTS];
  float voltage[CHAIN2_JOINTS];
} chain2_values;

/* Rest-to-rest from (0, 0) to (1, -0.5) rad in 1 s. Returns 0 on success. */
int chain2_plan(void);

/* The feed-forward at time t [s]. */
void chain2_sample(float t, chain2_values* out);

#ifdef __cplusplus
}
#endif

#endif
