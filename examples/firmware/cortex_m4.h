/* The few Cortex-M4 system registers the firmware touches (ARMv7-M ARM, B3.2 and B3.3). */
#ifndef FLATARM_FIRMWARE_CORTEX_M4_H
#define FLATARM_FIRMWARE_CORTEX_M4_H

#include <stdint.h>

#define CPACR (*(volatile uint32_t*)0xE000ED88u)    /* coprocessor access: CP10/CP11 = FPU */
#define SYST_CSR (*(volatile uint32_t*)0xE000E010u) /* SysTick control and status */
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u) /* SysTick reload value (24 bit) */
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u) /* SysTick current value, counts down */

#define SYST_CSR_ENABLE (1u << 0)
#define SYST_CSR_TICKINT (1u << 1)
#define SYST_CSR_CLKSOURCE (1u << 2) /* 1: the processor clock */

/* mps2-an386's processor clock (QEMU's "sysclk"), which SysTick counts. */
#define CPU_HZ 25000000u

#endif
