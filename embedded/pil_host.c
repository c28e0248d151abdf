/* The harness's platform on the host: stdio files named on the command line, no
 * instruction counter. */

#include <stdio.h>

#include "pil.h"

#define PIL_MAX_FILES 4

static FILE *pil_file(int fd, FILE *set, int assign)
{
    /* The two files of a run, by handle; kept here so that pil.h stays free of stdio. */
    static FILE *files[PIL_MAX_FILES];
    if (fd < 0 || fd >= PIL_MAX_FILES) {
        return NULL;
    }
    if (assign) {
        files[fd] = set;
    }
    return files[fd];
}

static int pil_open(const char *name, const char *mode)
{
    int fd;
    for (fd = 0; fd < PIL_MAX_FILES; ++fd) {
        if (pil_file(fd, NULL, 0) == NULL) {
            FILE *f = fopen(name, mode);
            if (f == NULL) {
                return -1;
            }
            pil_file(fd, f, 1);
            return fd;
        }
    }
    return -1;
}

int pil_open_read(const char *name)
{
    return pil_open(name, "rb");
}

int pil_open_write(const char *name)
{
    return pil_open(name, "wb");
}

int pil_read(int fd, void *buf, size_t n)
{
    FILE *f = pil_file(fd, NULL, 0);
    return f == NULL || fread(buf, 1, n, f) != n;
}

int pil_write(int fd, const void *buf, size_t n)
{
    FILE *f = pil_file(fd, NULL, 0);
    return f == NULL || fwrite(buf, 1, n, f) != n;
}

void pil_close(int fd)
{
    FILE *f = pil_file(fd, NULL, 0);
    if (f != NULL) {
        fclose(f);
        pil_file(fd, NULL, 1);
    }
}

void pil_message(const char *text)
{
    fputs(text, stderr);
}

void pil_counter_start(void)
{
}

void pil_files(int argc, char **argv, const char **trace, const char **result)
{
    *trace = argc > 1 ? argv[1] : "trace.bin";
    *result = argc > 2 ? argv[2] : "result.bin";
}
