/* Measures the generator's flash footprint the way firmware sees it: a program that only
 * plans and samples, whose map file tools/firmware-check reads (input sections by origin: the
 * C API with the core inlined, libm, libgcc, libc). No printf, no semihosting and no system
 * calls are linked: if the generator needed malloc, malloc's _sbrk would be undefined and the
 * link would fail. */
#include <stdint.h>

#include "flatarm/c/flatarm.h"

extern uint32_t __stack_top__;
void Reset_Handler(void);
int main(void);

volatile float probe_in, probe_out;

static flatarm_generator_f gen;

int main(void) {
  flatarm_params_f p;
  flatarm_params_default_f(&p);
  flatarm_generator_init_f(&gen);
  const float from[FLATARM_BOUNDARY_SIZE] = {probe_in};
  const float to[FLATARM_BOUNDARY_SIZE] = {probe_in};
  if (flatarm_plan_f(&gen, &p, from, to, probe_in, probe_in, 0) != FLATARM_OK) return 1;
  flatarm_values_f v;
  flatarm_sample_f(&gen, probe_in, &v);
  probe_out = v.voltage;
  return 0;
}

void Reset_Handler(void) {
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20; /* FPU on */
  __asm volatile("dsb\n\tisb" ::: "memory");
  (void)main();
  for (;;) {}
}

struct probe_vectors {
  uint32_t* initial_sp;
  void (*reset)(void);
};
__attribute__((section(".vectors"), used))
const struct probe_vectors probe_vectors = {&__stack_top__, Reset_Handler};
