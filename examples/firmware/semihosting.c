/* See semihosting.h. Operation numbers and the exit reason are from Arm's "Semihosting for
 * AArch32 and AArch64"; on M-profile the trap is BKPT 0xAB with the operation in r0 and the
 * argument (a pointer to a parameter block) in r1. */
#include "semihosting.h"

#include <stdint.h>

enum {
  SYS_OPEN = 0x01,
  SYS_WRITE = 0x05,
  SYS_EXIT_EXTENDED = 0x20,
  ADP_STOPPED_APPLICATION_EXIT = 0x20026,
  OPEN_MODE_W = 4, /* "w": ":tt" opened for writing is the host's stdout */
};

static intptr_t semihost_call(intptr_t op, const void* arg) {
  register intptr_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

static intptr_t console = -1;

void semihost_write(const char* s, size_t n) {
  if (console < 0) {
    const uintptr_t open_args[3] = {(uintptr_t) ":tt", OPEN_MODE_W, 3};
    console = semihost_call(SYS_OPEN, open_args);
  }
  const uintptr_t write_args[3] = {(uintptr_t)console, (uintptr_t)s, n};
  (void)semihost_call(SYS_WRITE, write_args);
}

void semihost_exit(int status) {
  const uintptr_t exit_args[2] = {ADP_STOPPED_APPLICATION_EXIT, (uintptr_t)status};
  (void)semihost_call(SYS_EXIT_EXTENDED, exit_args);
  for (;;) {}
}
