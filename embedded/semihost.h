/* ARM semihosting (the host services QEMU gives a bare-metal program through BKPT 0xAB):
 * the file and exit calls the processor-in-the-loop harness needs. */
#ifndef NHM_SEMIHOST_H
#define NHM_SEMIHOST_H

#include <stddef.h>

/* Open modes of SYS_OPEN: binary read and binary write (truncate). */
#define NHM_SH_READ_BINARY 1
#define NHM_SH_WRITE_BINARY 5

int nhm_sh_open(const char *name, int mode);
/* Returns how many of the n bytes were NOT transferred (0 on success). */
size_t nhm_sh_read(int fd, void *buf, size_t n);
size_t nhm_sh_write(int fd, const void *buf, size_t n);
void nhm_sh_close(int fd);
void nhm_sh_write0(const char *text);
/* Ends the emulator with this exit status (SYS_EXIT_EXTENDED). */
void nhm_sh_exit(int status) __attribute__((noreturn));

#endif /* NHM_SEMIHOST_H */
