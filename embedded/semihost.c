/* ARM semihosting calls: operation in r0, a pointer to its argument block in r1, the
 * result back in r0. */

#include "semihost.h"

#include <stdint.h>
#include <string.h>

#define SYS_OPEN 0x01
#define SYS_CLOSE 0x02
#define SYS_WRITE0 0x04
#define SYS_WRITE 0x05
#define SYS_READ 0x06
#define SYS_EXIT_EXTENDED 0x20
#define ADP_STOPPED_APPLICATION_EXIT 0x20026

static int32_t nhm_sh_call(int32_t op, const void *arg)
{
    register int32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

int nhm_sh_open(const char *name, int mode)
{
    uint32_t block[3];
    block[0] = (uint32_t)(uintptr_t)name;
    block[1] = (uint32_t)mode;
    block[2] = (uint32_t)strlen(name);
    return nhm_sh_call(SYS_OPEN, block);
}

size_t nhm_sh_read(int fd, void *buf, size_t n)
{
    uint32_t block[3];
    block[0] = (uint32_t)fd;
    block[1] = (uint32_t)(uintptr_t)buf;
    block[2] = (uint32_t)n;
    return (size_t)nhm_sh_call(SYS_READ, block);
}

size_t nhm_sh_write(int fd, const void *buf, size_t n)
{
    uint32_t block[3];
    block[0] = (uint32_t)fd;
    block[1] = (uint32_t)(uintptr_t)buf;
    block[2] = (uint32_t)n;
    return (size_t)nhm_sh_call(SYS_WRITE, block);
}

void nhm_sh_close(int fd)
{
    uint32_t block[1];
    block[0] = (uint32_t)fd;
    (void)nhm_sh_call(SYS_CLOSE, block);
}

void nhm_sh_write0(const char *text)
{
    (void)nhm_sh_call(SYS_WRITE0, text);
}

void nhm_sh_exit(int status)
{
    uint32_t block[2];
    block[0] = ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (uint32_t)status;
    (void)nhm_sh_call(SYS_EXIT_EXTENDED, block);
    for (;;) {
    }
}
