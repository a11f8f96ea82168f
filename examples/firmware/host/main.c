/* The firmware's computation (move.c) built for the host with -ffp-contract=off: its output
 * must equal the Cortex-M4F's bit for bit (tools/firmware-check compares them). */
#include <stdio.h>

#include "move.h"

static void print(const char* line) { fputs(line, stdout); }

int main(void) {
  const flatarm_result r = move_plan();
  if (r != FLATARM_OK) {
    fprintf(stderr, "plan failed: %s\n", flatarm_result_name(r));
    return 1;
  }
  for (uint32_t k = 0; k < MOVE_CYCLES; ++k) move_cycle(k, print);
  move_print_checksum(print);
  return 0;
}
