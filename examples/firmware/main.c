/* Cortex-M4F firmware: the paper's move sampled from the SysTick interrupt at 1 kHz, the way
 * a motor controller's control cycle would, then the cost of one sample counted in
 * instructions. Output goes to the semihosting console; main's return value is QEMU's exit
 * status. */
#include <stdint.h>
#include <string.h>

#include "cortex_m4.h"
#include "flatarm/c/tracker.h"
#include "move.h"
#include "semihosting.h"

void SysTick_Handler(void);

static void print(const char* line) { semihost_write(line, strlen(line)); }

static volatile uint32_t cycle; /* the next control cycle; written by the interrupt */

/* The control cycle: one sample per interrupt. Lazy FPU stacking saves the caller's float
 * registers only when the handler uses them. */
void SysTick_Handler(void) {
  if (cycle < MOVE_CYCLES) {
    move_cycle(cycle, print);
    ++cycle;
  }
}

static void run_move(void) {
  SYST_CVR = 0;
  SYST_RVR = CPU_HZ / 1000u - 1u;
  SYST_CSR = SYST_CSR_CLKSOURCE | SYST_CSR_TICKINT | SYST_CSR_ENABLE;
  while (cycle < MOVE_CYCLES) __asm volatile("wfi");
  SYST_CSR = 0;
}

/* Instruction counting. QEMU does not emulate DWT CYCCNT, but with -icount shift=0 every
 * instruction advances virtual time by 1 ns and SysTick counts virtual time: the count is
 * deterministic. Its scale (instructions per tick) is measured on a loop of known length. */
static void timer_free_run(void) {
  SYST_CSR = 0;
  SYST_RVR = 0xFFFFFFu;
  SYST_CVR = 0;
  SYST_CSR = SYST_CSR_CLKSOURCE | SYST_CSR_ENABLE;
  while (SYST_CVR == 0) {} /* the reload value is taken on the first tick */
}

#define CALIB_LOOPS 1000000u /* 2 instructions each */
#define BENCH_SAMPLES 10000u

static uint32_t ticks_calibration(void) {
  const uint32_t start = SYST_CVR;
  uint32_t n = CALIB_LOOPS;
  __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
  return start - SYST_CVR;
}

static volatile float sink;

static uint32_t ticks_samples(void) {
  const flatarm_generator_f* gen = move_generator();
  flatarm_values_f v;
  uint32_t k = 0;
  const uint32_t start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    flatarm_sample_f(gen, (float)k * 1e-3f, &v);
    sink = v.voltage;
    if (++k == MOVE_CYCLES) k = 0;
  }
  return start - SYST_CVR;
}

/* The same loop without the sample. */
static uint32_t ticks_empty(void) {
  uint32_t k = 0;
  const uint32_t start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    sink = (float)k * 1e-3f;
    if (++k == MOVE_CYCLES) k = 0;
  }
  return start - SYST_CVR;
}

/* Generator + controller per cycle: the hold sample and the tracker's voltage from two encoder
 * angles (synthetic: a motor 2 counts behind a straight line, a constant deflection). */
static flatarm_tracker_f tracker;

static uint32_t ticks_track(void) {
  const flatarm_generator_f* gen = move_generator();
  flatarm_tracker_output_f u;
  uint32_t k = 0;
  const uint32_t start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    const float t = (float)k * 1e-3f;
    flatarm_track_f(&tracker, gen, t, t * 0.06f - 3.0e-3f, -8.8e-3f, &u);
    sink = u.voltage;
    if (++k == MOVE_CYCLES) {
      k = 0;
      flatarm_tracker_reset_f(&tracker);
    }
  }
  return start - SYST_CVR;
}

/* The same loop without the cycle's work. */
static uint32_t ticks_track_empty(void) {
  uint32_t k = 0;
  const uint32_t start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    const float t = (float)k * 1e-3f;
    sink = t * 0.06f - 3.0e-3f;
    if (++k == MOVE_CYCLES) k = 0;
  }
  return start - SYST_CVR;
}

static void print_count(const char* name, uint32_t value) {
  char line[64] = "icount ";
  char* o = line + strlen(line);
  const size_t n = strlen(name);
  memcpy(o, name, n);
  o += n;
  *o++ = ' ';
  char digits[10];
  int d = 0;
  do {
    digits[d++] = (char)('0' + value % 10u);
    value /= 10u;
  } while (value != 0 && d < 10);
  while (d > 0) *o++ = digits[--d];
  *o++ = '\n';
  *o = '\0';
  print(line);
}

int main(void) {
  const flatarm_result r = move_plan();
  if (r != FLATARM_OK) {
    print("plan failed\n");
    return 10 + (int)r;
  }
  run_move();
  move_print_checksum(print);

  timer_free_run();
  print_count("calibration_instructions", 2u * CALIB_LOOPS);
  print_count("calibration_ticks", ticks_calibration());
  print_count("samples", BENCH_SAMPLES);
  print_count("sample_loop_ticks", ticks_samples());
  print_count("empty_loop_ticks", ticks_empty());
  if (flatarm_tracker_init_f(&tracker, move_generator(), NULL) != FLATARM_TRACKER_OK) {
    print("tracker init failed\n");
    return 20;
  }
  print_count("track_loop_ticks", ticks_track());
  print_count("track_empty_loop_ticks", ticks_track_empty());
  return 0;
}
