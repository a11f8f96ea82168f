/* Reset and vector table for a Cortex-M4F on QEMU's mps2-an386 (see mps2_an386.ld). Linked
 * with -nostartfiles: this is the whole C run-time start-up. */
#include <stdint.h>

#include "cortex_m4.h"
#include "semihosting.h"

extern uint32_t __data_load__, __data_start__, __data_end__, __bss_start__, __bss_end__;
extern uint32_t __stack_top__;
extern void (*const __init_array_start__[])(void), (*const __init_array_end__[])(void);
extern int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void);

/* The FPU is off at reset and the first float instruction would fault: CP10 and CP11 get
 * full access before anything else runs. */
void Reset_Handler(void) {
  CPACR |= 0xFu << 20;
  __asm volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *src = &__data_load__, *dst = &__data_start__; dst < &__data_end__;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0;
  /* Static constructors (none today: the C API's C++ needs none). */
  for (void (*const* f)(void) = __init_array_start__; f < __init_array_end__; ++f) (*f)();
  semihost_exit(main()); /* main's return value becomes QEMU's exit status */
}

/* An unexpected exception ends the run with a status the check reports instead of hanging. */
void Default_Handler(void) { semihost_exit(0x7f); }

typedef void (*handler)(void);

/* The stack pointer, then the 15 system exceptions; no device interrupts are used. */
struct vector_table {
  uint32_t* initial_sp;
  handler exceptions[15];
};

__attribute__((section(".vectors"), used)) const struct vector_table vector_table = {
    &__stack_top__,
    {
        Reset_Handler,
        Default_Handler, /* NMI */
        Default_Handler, /* HardFault */
        Default_Handler, /* MemManage */
        Default_Handler, /* BusFault */
        Default_Handler, /* UsageFault */
        0,
        0,
        0,
        0,
        Default_Handler, /* SVCall */
        Default_Handler, /* DebugMonitor */
        0,
        Default_Handler, /* PendSV */
        SysTick_Handler,
    },
};
