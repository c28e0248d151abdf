/* The processor-in-the-loop harness's view of its platform: file I/O, an instruction
 * counter and the stack pointer. pil_target.c implements it on the Cortex-M under QEMU
 * (semihosting, SysTick under -icount), pil_host.c on the host (stdio, no counter), so the
 * one harness.c runs the same controller code on both. */
#ifndef NHM_PIL_H
#define NHM_PIL_H

#include <stddef.h>
#include <stdint.h>

/* Opaque file handle; negative on failure. */
int pil_open_read(const char *name);
int pil_open_write(const char *name);
/* 0 when all n bytes were transferred, else nonzero. */
int pil_read(int fd, void *buf, size_t n);
int pil_write(int fd, const void *buf, size_t n);
void pil_close(int fd);
void pil_message(const char *text);

/* Start the counter; then pil_counter() is a free-running down-count (24 bits on the
 * target) whose difference over a span is proportional to the instructions executed in
 * it (the emulator's -icount clock); always 0 on the host. */
void pil_counter_start(void);
#define PIL_COUNTER_MASK 0xFFFFFFu

/* The trace and the result: names on the host, fixed names in the emulator's directory
 * on the target. */
void pil_files(int argc, char **argv, const char **trace, const char **result);

/* Stack painting on the target: the words of the PIL_PAINT_BYTES below the current stack
 * pointer are set to PIL_PAINT before a step; after it, the deepest word that changed is
 * how deep the step went. Inline in the caller so that no frame of its own sits in the
 * painted span. */
#define PIL_PAINT 0xA5C3E1F7u
#define PIL_PAINT_BYTES 8192u

#if defined(__arm__)
/* SysTick's current value, read inline: no call between the two reads around a step. */
static inline uint32_t pil_counter(void)
{
    return *(volatile uint32_t *)0xE000E018u;
}

static inline uintptr_t pil_sp(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}
#define PIL_HAS_STACK 1
#else
static inline uint32_t pil_counter(void)
{
    return 0;
}

static inline uintptr_t pil_sp(void)
{
    return 0;
}
#define PIL_HAS_STACK 0
#endif

#endif /* NHM_PIL_H */
