/* See move.h. Plain C, no printf: the output is formatted by hand so that the target needs
 * neither stdio buffers nor a float formatter, and floats are printed as their bits so that
 * the comparison with the host is exact. */
#include "move.h"

#include "flatarm/c/tracker.h"

#include <string.h>

static flatarm_generator_f generator;
static uint32_t checksum = 2166136261u; /* FNV-1a offset basis */
static uint32_t cycles;

flatarm_result move_plan(void) {
  flatarm_params_f p;
  flatarm_params_default_f(&p);
  flatarm_generator_init_f(&generator);
  return flatarm_plan_rest_to_rest_f(&generator, &p, 0.0f, 0.06f, 0.0f, 1.0f, NULL);
}

const flatarm_generator_f* move_generator(void) { return &generator; }

static uint32_t bits(float v) {
  uint32_t u;
  memcpy(&u, &v, sizeof u);
  return u;
}

static void fold(uint32_t word) {
  for (int i = 0; i < 4; ++i) {
    checksum ^= (word >> (8 * i)) & 0xffu;
    checksum *= 16777619u; /* FNV prime */
  }
}

void move_hex(char* out, uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  for (int i = 7; i >= 0; --i) {
    out[i] = digits[v & 0xfu];
    v >>= 4;
  }
}

/* The cycles whose samples are printed: both ends, around the midpoint where the
 * evaluation switches from the start to the end expansion, and a few in between. */
static int printed(uint32_t k) {
#ifdef MOVE_PRINT_ALL
  return k < MOVE_CYCLES;
#endif
  static const uint32_t list[] = {0, 1, 100, 250, 499, 500, 501, 750, 900, 999, 1000};
  for (unsigned i = 0; i < sizeof list / sizeof list[0]; ++i)
    if (list[i] == k) return 1;
  return 0;
}

void move_cycle(uint32_t k, move_print_fn print) {
  flatarm_values_f s, hold;
  const flatarm_phase phase = flatarm_sample_f(&generator, (float)k * 1e-3f, &s);
  /* What the amplifier holds over [t_k, t_k + 1 ms): the feed-forward at the period's midpoint
   * (at t_k the first period would get none of the Coulomb term, which switches on just after
   * t1). Its voltage is checked too; its states are the generator's at another t. */
  flatarm_sample_hold_f(&generator, (float)k * 1e-3f, 1e-3f, &hold);
  fold(bits(hold.voltage));
  const float values[] = {s.t,          s.y[0],       s.y[1],      s.y[2],    s.y[3],
                          s.y[4],       s.theta,      s.theta_dot, s.alpha,   s.alpha_dot,
                          s.theta_ddot, s.alpha_ddot, s.torque,    s.current, s.voltage};
  enum { kValues = sizeof values / sizeof values[0] };
  for (unsigned i = 0; i < kValues; ++i) fold(bits(values[i]));
  fold((uint32_t)phase);
  ++cycles;
  if (!printed(k)) return;
  /* "sample kkkk phase p" then the 15 values: t y y' y'' y''' y'''' theta theta' alpha
   * alpha' theta'' alpha'' torque current voltage. */
  char line[32 + 9 * kValues];
  char* o = line;
  memcpy(o, "sample ", 7);
  o += 7;
  for (uint32_t d = 1000; d > 0; d /= 10) *o++ = (char)('0' + (k / d) % 10);
  memcpy(o, " phase ", 7);
  o += 7;
  *o++ = (char)('0' + (int)phase);
  for (unsigned i = 0; i < kValues; ++i) {
    *o++ = ' ';
    move_hex(o, bits(values[i]));
    o += 8;
  }
  *o++ = '\n';
  *o = '\0';
  print(line);
}

void move_print_checksum(move_print_fn print) {
  char line[] = "checksum fnv1a xxxxxxxx over nnnn samples\n";
  move_hex(line + 15, checksum);
  char* n = line + 29;
  for (uint32_t d = 1000; d > 0; d /= 10) *n++ = (char)('0' + (cycles / d) % 10);
  print(line);
}
