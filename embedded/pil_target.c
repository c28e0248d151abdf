/* The harness's platform on the Cortex-M under QEMU: semihosting files in the emulator's
 * working directory, SysTick as the instruction counter. Under -icount the emulator's
 * virtual clock advances a fixed time per instruction, and SysTick counts that clock, so
 * ticks over a span are instructions times a constant the harness calibrates. */

#include "pil.h"
#include "semihost.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

int pil_open_read(const char *name)
{
    return nhm_sh_open(name, NHM_SH_READ_BINARY);
}

int pil_open_write(const char *name)
{
    return nhm_sh_open(name, NHM_SH_WRITE_BINARY);
}

int pil_read(int fd, void *buf, size_t n)
{
    return nhm_sh_read(fd, buf, n) != 0;
}

int pil_write(int fd, const void *buf, size_t n)
{
    return nhm_sh_write(fd, buf, n) != 0;
}

void pil_close(int fd)
{
    nhm_sh_close(fd);
}

void pil_message(const char *text)
{
    nhm_sh_write0(text);
}

void pil_counter_start(void)
{
    SYST_CSR = 0;
    SYST_RVR = PIL_COUNTER_MASK;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enabled, the processor clock, no interrupt */
}

void pil_files(int argc, char **argv, const char **trace, const char **result)
{
    (void)argc;
    (void)argv;
    *trace = "trace.bin";
    *result = "result.bin";
}
