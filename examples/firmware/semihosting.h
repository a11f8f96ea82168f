/* ARM semihosting, the three calls the firmware needs (console out and exit with a status).
 * Written out rather than taken from librdimon: librdimon's system-call object brings
 * newlib's stdio initialisation and with it malloc and _sbrk into every program that writes
 * through it, and this firmware is meant to link no allocator at all. */
#ifndef FLATARM_FIRMWARE_SEMIHOSTING_H
#define FLATARM_FIRMWARE_SEMIHOSTING_H

#include <stddef.h>

/* Writes n bytes to the host's stdout (QEMU's stdout). */
void semihost_write(const char* s, size_t n);

/* Ends the emulation; status becomes QEMU's exit status. */
__attribute__((noreturn)) void semihost_exit(int status);

#endif
