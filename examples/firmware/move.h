/* The firmware's computation, shared by the Cortex-M4F program (main.c) and the host build
 * that checks it bit for bit (host/main.c): the paper's move planned in float and sampled
 * once per 1 kHz control cycle. */
#ifndef FLATARM_FIRMWARE_MOVE_H
#define FLATARM_FIRMWARE_MOVE_H

#include <stdint.h>

#include "flatarm/c/flatarm.h"

/* Cycles 0..MOVE_CYCLES-1 sample t = k / 1000 s over the 1 s move: 1001 samples. */
#define MOVE_CYCLES 1001u

/* Writes one line of output (the platform's: semihosting on the target, stdout on the host). */
typedef void (*move_print_fn)(const char* line);

/* Plans 0 -> 0.06 rad in 1 s with Table 1 (Eq. (17)); returns the flatarm_result. */
flatarm_result move_plan(void);

/* The generator planned by move_plan (for the instruction-count loop). */
const flatarm_generator_f* move_generator(void);

/* Control cycle k: samples t = k * 1e-3f and the voltage to hold over [k, k + 1) ms, folds every value into
 * the checksum and prints a handful of cycles as the hex bits of each float. */
void move_cycle(uint32_t k, move_print_fn print);

/* Prints the checksum line over every cycle run so far. */
void move_print_checksum(move_print_fn print);

/* Formats v as 8 hex digits into out[0..7] (no terminator). */
void move_hex(char* out, uint32_t v);

#endif
