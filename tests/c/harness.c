/* Memory-safety and status harness for the generated C (issue 7), driven by
 * tests/test_c_hardening.py.
 *
 *     harness CASES RESULTS
 *
 * CASES (written by the test, native byte order): int32 magic, int32 function count,
 * then per function: char[64] name, int32 n_in, int32 in_size[n_in], int32 n_out,
 * int32 out_size[n_out], int32 n_cases, and n_cases rows of every input (p last), as
 * doubles. RESULTS: per case, the status and every output, as doubles.
 *
 * The functions come from harness_table.h, which the test writes from the manifest:
 * an entry per function with its port sizes taken from the generated header's
 * <NAME>_<PORT>_SIZE macros and a wrapper that calls it. The sizes the test declares
 * must equal the header's, so the manifest, the headers and the cases agree.
 *
 * Each case is called twice:
 *  1. inputs and outputs in heap blocks of exactly their size: AddressSanitizer (or
 *     valgrind) sees any read or write past an end;
 *  2. outputs inside a larger block, between guard canaries: a write just outside an
 *     output array, which an allocator's redzone need not catch, changes a canary.
 * Outputs are prefilled with a sentinel NaN payload no arithmetic produces. Checked:
 * both calls give the same status and bit-identical outputs; the status is a
 * documented one; on any nonzero status every output still holds the sentinel; on
 * NHM_OK every output was written and is finite; no input changed; no canary moved.
 * Each violation is printed; the exit status is 1 if there was any, 2 on bad usage. */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nhm_common.h"

#ifdef NHM_REAL_FLOAT
#error "the harness compares doubles bit for bit: build it with real = double"
#endif

#define HARNESS_MAGIC 0x48484d4e /* "NMHH" */
#define HARNESS_MAX_PORTS 8
#define HARNESS_NAME_LEN 64
#define GUARD 8 /* canaries on each side of an output array */

typedef int (*harness_call)(const real *const *in, real *const *out);

typedef struct {
    const char *name;
    int n_in;
    int in_size[HARNESS_MAX_PORTS];
    int n_out;
    int out_size[HARNESS_MAX_PORTS];
    harness_call call;
} harness_fn;

#include "harness_table.h"

static const uint64_t SENTINEL_BITS = 0x7ff8dead5e47f111ULL;
static const uint64_t CANARY_BITS = 0x7ff4c0ffee00c0deULL;

static long violations = 0;

static double from_bits(uint64_t bits)
{
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

static uint64_t to_bits(double d)
{
    uint64_t bits;
    memcpy(&bits, &d, sizeof bits);
    return bits;
}

static void violation(const char *fn, long k, const char *what, int port, int index)
{
    ++violations;
    if (violations <= 50) {
        fprintf(stderr, "%s case %ld: %s (port %d, element %d)\n", fn, k, what, port, index);
    }
}

static void *checked_malloc(size_t n)
{
    void *p = malloc(n > 0 ? n : 1);
    if (p == NULL) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    return p;
}

static int read_i32(FILE *f, int32_t *v)
{
    return fread(v, sizeof *v, 1, f) == 1;
}

static const harness_fn *lookup(const char *name)
{
    size_t i;
    for (i = 0; i < sizeof HARNESS_FNS / sizeof HARNESS_FNS[0]; ++i) {
        if (strcmp(HARNESS_FNS[i].name, name) == 0) {
            return &HARNESS_FNS[i];
        }
    }
    return NULL;
}

/* Run one case; write its status and the first call's outputs to out_row. */
static void run_case(const harness_fn *fn, long k, const double *row, double *out_row)
{
    const real *in_exact[HARNESS_MAX_PORTS];
    real *in_copy[HARNESS_MAX_PORTS];
    real *out_exact[HARNESS_MAX_PORTS];
    real *out_block[HARNESS_MAX_PORTS];
    real *out_guarded[HARNESS_MAX_PORTS];
    int status[2];
    int j, i, off = 0;

    for (j = 0; j < fn->n_in; ++j) {
        in_copy[j] = checked_malloc((size_t)fn->in_size[j] * sizeof(real));
        memcpy(in_copy[j], row + off, (size_t)fn->in_size[j] * sizeof(real));
        in_exact[j] = in_copy[j];
        off += fn->in_size[j];
    }
    for (j = 0; j < fn->n_out; ++j) {
        int n = fn->out_size[j];
        out_exact[j] = checked_malloc((size_t)n * sizeof(real));
        out_block[j] = checked_malloc((size_t)(n + 2 * GUARD) * sizeof(real));
        for (i = 0; i < n; ++i) {
            out_exact[j][i] = from_bits(SENTINEL_BITS);
        }
        for (i = 0; i < n + 2 * GUARD; ++i) {
            out_block[j][i] = from_bits(i < GUARD || i >= n + GUARD ? CANARY_BITS : SENTINEL_BITS);
        }
        out_guarded[j] = out_block[j] + GUARD;
    }

    status[0] = fn->call(in_exact, out_exact);
    status[1] = fn->call(in_exact, out_guarded);

    if (status[0] != status[1]) {
        violation(fn->name, k, "two calls gave different statuses", -1, -1);
    }
    if (status[0] < NHM_OK || status[0] > NHM_ERR_PARAM) {
        violation(fn->name, k, "undocumented status", -1, -1);
    }
    off = 0;
    for (j = 0; j < fn->n_in; ++j) {
        for (i = 0; i < fn->in_size[j]; ++i) {
            if (to_bits(in_copy[j][i]) != to_bits(row[off + i])) {
                violation(fn->name, k, "input changed", j, i);
            }
        }
        off += fn->in_size[j];
    }
    out_row[0] = (double)status[0];
    off = 1;
    for (j = 0; j < fn->n_out; ++j) {
        int n = fn->out_size[j];
        for (i = 0; i < GUARD; ++i) {
            if (to_bits(out_block[j][i]) != CANARY_BITS) {
                violation(fn->name, k, "write before an output array", j, i - GUARD);
            }
            if (to_bits(out_block[j][n + GUARD + i]) != CANARY_BITS) {
                violation(fn->name, k, "write after an output array", j, n + i);
            }
        }
        for (i = 0; i < n; ++i) {
            uint64_t a = to_bits(out_exact[j][i]), b = to_bits(out_guarded[j][i]);
            if (a != b) {
                violation(fn->name, k, "two calls gave different outputs", j, i);
            }
            if (status[0] != NHM_OK && a != SENTINEL_BITS) {
                violation(fn->name, k, "output written on error", j, i);
            }
            if (status[0] == NHM_OK && (a == SENTINEL_BITS || !isfinite(out_exact[j][i]))) {
                violation(fn->name, k, "NHM_OK but an output unwritten or not finite", j, i);
            }
            out_row[off + i] = out_exact[j][i];
        }
        off += n;
        free(out_exact[j]);
        free(out_block[j]);
    }
    for (j = 0; j < fn->n_in; ++j) {
        free(in_copy[j]);
    }
}

static int run_block(FILE *in, FILE *out)
{
    char name[HARNESS_NAME_LEN + 1];
    int32_t n_in, n_out, n_cases, size;
    int sizes_in = 0, sizes_out = 1, j;
    long k;
    const harness_fn *fn;
    double *row, *out_row;

    memset(name, 0, sizeof name);
    if (fread(name, 1, HARNESS_NAME_LEN, in) != HARNESS_NAME_LEN) {
        return 0;
    }
    fn = lookup(name);
    if (fn == NULL) {
        fprintf(stderr, "%s: not in harness_table.h\n", name);
        exit(2);
    }
    if (!read_i32(in, &n_in) || n_in != fn->n_in) {
        fprintf(stderr, "%s: input count differs from the header's\n", name);
        exit(2);
    }
    for (j = 0; j < n_in; ++j) {
        if (!read_i32(in, &size) || size != fn->in_size[j]) {
            fprintf(stderr, "%s: input %d size differs from the header's\n", name, j);
            exit(2);
        }
        sizes_in += size;
    }
    if (!read_i32(in, &n_out) || n_out != fn->n_out) {
        fprintf(stderr, "%s: output count differs from the header's\n", name);
        exit(2);
    }
    for (j = 0; j < n_out; ++j) {
        if (!read_i32(in, &size) || size != fn->out_size[j]) {
            fprintf(stderr, "%s: output %d size differs from the header's\n", name, j);
            exit(2);
        }
        sizes_out += size;
    }
    if (!read_i32(in, &n_cases) || n_cases < 0) {
        fprintf(stderr, "%s: bad case count\n", name);
        exit(2);
    }
    row = checked_malloc((size_t)sizes_in * sizeof(double));
    out_row = checked_malloc((size_t)sizes_out * sizeof(double));
    for (k = 0; k < n_cases; ++k) {
        if (fread(row, sizeof(double), (size_t)sizes_in, in) != (size_t)sizes_in) {
            fprintf(stderr, "%s: truncated at case %ld\n", name, k);
            exit(2);
        }
        run_case(fn, k, row, out_row);
        if (fwrite(out_row, sizeof(double), (size_t)sizes_out, out) != (size_t)sizes_out) {
            fprintf(stderr, "write failed\n");
            exit(2);
        }
    }
    free(row);
    free(out_row);
    return 1;
}

int main(int argc, char **argv)
{
    FILE *in, *out;
    int32_t magic, n_functions, b;

    if (argc != 3) {
        fprintf(stderr, "usage: %s CASES RESULTS\n", argv[0]);
        return 2;
    }
    in = fopen(argv[1], "rb");
    out = fopen(argv[2], "wb");
    if (in == NULL || out == NULL) {
        fprintf(stderr, "cannot open %s or %s\n", argv[1], argv[2]);
        return 2;
    }
    if (!read_i32(in, &magic) || magic != HARNESS_MAGIC || !read_i32(in, &n_functions)) {
        fprintf(stderr, "%s: not a harness case file\n", argv[1]);
        return 2;
    }
    for (b = 0; b < n_functions; ++b) {
        if (!run_block(in, out)) {
            fprintf(stderr, "%s: %d function blocks announced, %d found\n", argv[1],
                    (int)n_functions, (int)b);
            return 2;
        }
    }
    fclose(in);
    if (fclose(out) != 0) {
        fprintf(stderr, "cannot write %s\n", argv[2]);
        return 2;
    }
    printf("%d functions, %ld violations\n", (int)n_functions, violations);
    return violations == 0 ? 0 : 1;
}
