/* Cortex-M4F firmware for the two-joint elastic chain (chain2_move.h): the move sampled at
 * 1 kHz, a few samples printed as float bits for the host to compare, then the cost of one
 * sample in instructions (counted as in main.c: QEMU -icount shift=0 drives SysTick). Checked
 * by tools/firmware-check-chain. */
#include <stdint.h>
#include <string.h>

#include "chain2_move.h"
#include "cortex_m4.h"
#include "semihosting.h"

void SysTick_Handler(void);
void SysTick_Handler(void) {}

static void print(const char* line) { semihost_write(line, strlen(line)); }

static char* put_hex(char* o, uint32_t v) {
  for (int i = 7; i >= 0; --i) *o++ = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
  return o;
}

static char* put_dec(char* o, uint32_t v) {
  char digits[10];
  int d = 0;
  do {
    digits[d++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0 && d < 10);
  while (d > 0) *o++ = digits[--d];
  return o;
}

static uint32_t bits(float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  return u;
}

static void print_count(const char* name, uint32_t value) {
  char line[64] = "icount ";
  char* o = line + strlen(line);
  memcpy(o, name, strlen(name));
  o += strlen(name);
  *o++ = ' ';
  o = put_dec(o, value);
  *o++ = '\n';
  *o = '\0';
  print(line);
}

#define CYCLES 1001u
#define CALIB_LOOPS 1000000u /* 2 instructions each */
#define BENCH_SAMPLES 2000u

static volatile float sink;

int main(void) {
  if (chain2_plan() != 0) {
    print("plan failed\n");
    return 10;
  }
  /* "sample K q0 q1 theta0 theta1 alpha0 alpha1 torque0 torque1 voltage0 voltage1" (float bits). */
  for (uint32_t k = 0; k < CYCLES; k += 125u) {
    chain2_values v;
    chain2_sample((float)k * 1e-3f, &v);
    char line[160] = "sample ";
    char* o = line + strlen(line);
    o = put_dec(o, k);
    const float* fields[5] = {v.q, v.theta, v.alpha, v.torque, v.voltage};
    for (int f = 0; f < 5; ++f)
      for (int j = 0; j < CHAIN2_JOINTS; ++j) {
        *o++ = ' ';
        o = put_hex(o, bits(fields[f][j]));
      }
    *o++ = '\n';
    *o = '\0';
    print(line);
  }

  SYST_CSR = 0;
  SYST_RVR = 0xFFFFFFu;
  SYST_CVR = 0;
  SYST_CSR = SYST_CSR_CLKSOURCE | SYST_CSR_ENABLE;
  while (SYST_CVR == 0) {}
  uint32_t start = SYST_CVR;
  uint32_t n = CALIB_LOOPS;
  __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
  const uint32_t calib = start - SYST_CVR;

  chain2_values v;
  uint32_t k = 0;
  start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    chain2_sample((float)k * 1e-3f, &v);
    sink = v.voltage[1];
    if (++k == CYCLES) k = 0;
  }
  const uint32_t loop = start - SYST_CVR;
  k = 0;
  start = SYST_CVR;
  for (uint32_t i = 0; i < BENCH_SAMPLES; ++i) {
    sink = (float)k * 1e-3f;
    if (++k == CYCLES) k = 0;
  }
  const uint32_t empty = start - SYST_CVR;
  print_count("calibration_instructions", 2u * CALIB_LOOPS);
  print_count("calibration_ticks", calib);
  print_count("samples", BENCH_SAMPLES);
  print_count("sample_loop_ticks", loop);
  print_count("empty_loop_ticks", empty);
  return 0;
}
