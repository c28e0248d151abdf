/* Bare-metal start of the processor-in-the-loop images (Cortex-M4F and Cortex-M7 under
 * QEMU): the vector table, the reset handler (data copied, bss zeroed, FPU enabled, main
 * called) and fault handlers that end the run with a nonzero exit status through
 * semihosting, so a fault never hangs the emulator. */

#include <stdint.h>

#include "semihost.h"

extern uint32_t nhm_data_start, nhm_data_end, nhm_data_load, nhm_bss_start, nhm_bss_end;
extern uint32_t nhm_stack_top;

int main(void);
void nhm_reset_handler(void);
void nhm_fault_handler(void);

/* CPACR: full access to coprocessors 10 and 11, the FPU. */
#define NHM_CPACR (*(volatile uint32_t *)0xE000ED88u)

/* The exception a fault handler reports in its exit status: 100 + the vector number. */
#define NHM_ICSR (*(volatile uint32_t *)0xE000ED04u)

typedef void (*nhm_vector)(void);

/* Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault and
 * the rest of the system exceptions; no interrupt is enabled by the harness. */
__attribute__((section(".vectors"), used)) static const nhm_vector nhm_vectors[16] = {
    (nhm_vector)(uintptr_t)&nhm_stack_top,
    nhm_reset_handler,
    nhm_fault_handler,
    nhm_fault_handler,
    nhm_fault_handler,
    nhm_fault_handler,
    nhm_fault_handler,
    0,
    0,
    0,
    0,
    nhm_fault_handler,
    nhm_fault_handler,
    0,
    nhm_fault_handler,
    nhm_fault_handler,
};

void nhm_reset_handler(void)
{
    uint32_t *src = &nhm_data_load;
    uint32_t *dst;
    for (dst = &nhm_data_start; dst < &nhm_data_end; ++dst) {
        *dst = *src++;
    }
    for (dst = &nhm_bss_start; dst < &nhm_bss_end; ++dst) {
        *dst = 0;
    }
    NHM_CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    nhm_sh_exit(main());
}

void nhm_fault_handler(void)
{
    nhm_sh_write0("pil: fault, the run is stopped\n");
    nhm_sh_exit(100 + (int)(NHM_ICSR & 0x1FFu));
}
