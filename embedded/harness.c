/* Processor-in-the-loop harness: one generated controller, stepped over a recorded trace.
 *
 * Built once per controller with PIL_PREFIX (e.g. nhm_ours_rig_controller), PIL_UPPER
 * (NHM_OURS_RIG_CONTROLLER) and PIL_HEADER ("nhm_ours_rig_controller.h"), for the target
 * (with pil_target.c, startup.c, semihost.c) or the host (with pil_host.c).
 *
 * The trace (little-endian, written by embedded/trace.py): "NHMT", u32 version, u32 n_y,
 * u32 n_p, u32 n_samples, f64 dt, f64 rate, f64 p[n_p], f64 y0[n_y], then per sample
 * f64 y[n_y] and f64 setpoint. Doubles are converted to real as they are read, so a float
 * build sees the same floats on every platform (IEEE round to nearest).
 *
 * The result: "NHMR", u32 version, u32 sizeof(real), u32 n_u, u32 n_dhat, u32 n_ref,
 * u32 n_samples, i32 init status, u32 sizeof the state struct, u32 counter ticks of an
 * empty span, u32 ticks of PIL_CAL_NOPS nops, u32 PIL_CAL_NOPS, u32 stack bytes measured
 * for init; then per sample i32 status, u32 ticks of the step, u32 stack bytes of the
 * step, real u[n_u], real dhat[n_dhat], real ref[n_ref] (the struct after the step). */

#include <string.h>

#include "pil.h"
#include PIL_HEADER

#define PIL_CAT2(a, b) a##b
#define PIL_CAT(a, b) PIL_CAT2(a, b)
#define CTL(name) PIL_CAT(PIL_PREFIX, name)
#define CTL_SIZE(name) PIL_CAT(PIL_UPPER, name)

#define N_Y CTL_SIZE(_Y_SIZE)
#define N_U CTL_SIZE(_U_SIZE)
#define N_REF CTL_SIZE(_REF_SIZE)
#define N_DHAT CTL_SIZE(_DHAT_SIZE)
#define N_P CTL_SIZE(_P_SIZE)

#define PIL_VERSION 1u
#define PIL_CAL_NOPS 1000u

typedef CTL(_t) pil_controller;

/* A record's bytes: status, ticks, stack, then the reals. */
#define PIL_RECORD_BYTES (3u * 4u + (N_U + N_DHAT + N_REF) * sizeof(real))

static int pil_fail(const char *what)
{
    pil_message("pil: ");
    pil_message(what);
    pil_message("\n");
    return 1;
}

static int pil_read_reals(int fd, real *out, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; ++i) {
        double v;
        if (pil_read(fd, &v, sizeof v)) {
            return 1;
        }
        out[i] = (real)v;
    }
    return 0;
}

static int pil_read_u32(int fd, uint32_t *v)
{
    return pil_read(fd, v, sizeof *v);
}

static unsigned char *pil_put(unsigned char *at, const void *what, size_t n)
{
    memcpy(at, what, n);
    return at + n;
}

/* The deepest painted word below sp that no longer holds the paint: the bytes used. */
static uint32_t pil_depth(uintptr_t sp)
{
    uint32_t used = 0;
    if (PIL_HAS_STACK) {
        const volatile uint32_t *w = (const volatile uint32_t *)(sp - PIL_PAINT_BYTES);
        for (; (uintptr_t)w < sp; ++w) {
            if (*w != PIL_PAINT) {
                used = (uint32_t)(sp - (uintptr_t)w);
                break;
            }
        }
    }
    return used;
}

static void pil_paint(uintptr_t sp)
{
    if (PIL_HAS_STACK) {
        volatile uint32_t *w = (volatile uint32_t *)(sp - PIL_PAINT_BYTES);
        for (; (uintptr_t)w < sp; ++w) {
            *w = PIL_PAINT;
        }
    }
}

/* The counter's ticks over an empty span and over PIL_CAL_NOPS nops: the emulator's
 * ticks per instruction, and what the two reads around a step add. */
static void pil_calibrate(uint32_t *empty, uint32_t *nops)
{
    uint32_t t0, t1;
    t0 = pil_counter();
    __asm__ volatile("" ::: "memory");
    t1 = pil_counter();
    *empty = (t0 - t1) & PIL_COUNTER_MASK;
    t0 = pil_counter();
    __asm__ volatile(".rept 1000\n\tnop\n\t.endr" ::: "memory");
    t1 = pil_counter();
    *nops = (t0 - t1) & PIL_COUNTER_MASK;
}

/* pil_paint and pil_depth are static and inlined: called from here, no frame of theirs
 * lies in the span below sp that init and step use. */
static int pil_run(int in, int out, uint32_t n_samples)
{
    static pil_controller ctl; /* one instance, zeroed: the harness's, not the controller's */
    real p[N_P], y[N_Y], y0[N_Y], u[N_U], dt_rate[2], setpoint;
    unsigned char header[4 * 14], record[PIL_RECORD_BYTES], *at;
    uint32_t k, v, cal_empty, cal_nops, t0, t1, stack;
    int32_t status;
    uintptr_t sp;

    if (pil_read_reals(in, dt_rate, 2) || pil_read_reals(in, p, N_P) ||
        pil_read_reals(in, y0, N_Y)) {
        return pil_fail("the trace ends inside its header");
    }
    pil_counter_start();
    pil_calibrate(&cal_empty, &cal_nops);
    sp = pil_sp();
    pil_paint(sp);
    status = CTL(_init)(&ctl, p, dt_rate[0], dt_rate[1], y0);
    stack = pil_depth(sp);

    at = header;
    at = pil_put(at, "NHMR", 4);
    v = PIL_VERSION;
    at = pil_put(at, &v, 4);
    v = (uint32_t)sizeof(real);
    at = pil_put(at, &v, 4);
    v = N_U;
    at = pil_put(at, &v, 4);
    v = N_DHAT;
    at = pil_put(at, &v, 4);
    v = N_REF;
    at = pil_put(at, &v, 4);
    at = pil_put(at, &n_samples, 4);
    at = pil_put(at, &status, 4);
    v = (uint32_t)sizeof(pil_controller);
    at = pil_put(at, &v, 4);
    at = pil_put(at, &cal_empty, 4);
    at = pil_put(at, &cal_nops, 4);
    v = PIL_CAL_NOPS;
    at = pil_put(at, &v, 4);
    at = pil_put(at, &stack, 4);
    if (pil_write(out, header, (size_t)(at - header))) {
        return pil_fail("cannot write the result header");
    }
    if (status != 0) {
        return 0; /* the result says why: nothing to step */
    }
    for (k = 0; k < n_samples; ++k) {
        if (pil_read_reals(in, y, N_Y) || pil_read_reals(in, &setpoint, 1)) {
            return pil_fail("the trace ends before its last sample");
        }
        pil_paint(sp);
        t0 = pil_counter();
        __asm__ volatile("" ::: "memory");
        status = CTL(_step)(&ctl, y, setpoint, u);
        __asm__ volatile("" ::: "memory");
        t1 = pil_counter();
        stack = pil_depth(sp);
        v = (t0 - t1) & PIL_COUNTER_MASK;
        at = record;
        at = pil_put(at, &status, 4);
        at = pil_put(at, &v, 4);
        at = pil_put(at, &stack, 4);
        at = pil_put(at, u, sizeof u);
        at = pil_put(at, ctl.dhat, sizeof ctl.dhat);
        at = pil_put(at, ctl.ref, sizeof ctl.ref);
        if (pil_write(out, record, (size_t)(at - record))) {
            return pil_fail("cannot write a result record");
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *trace_name, *result_name;
    char magic[4];
    uint32_t version, n_y, n_p, n_samples;
    int in, out, rc;

    pil_files(argc, argv, &trace_name, &result_name);
    in = pil_open_read(trace_name);
    if (in < 0) {
        return pil_fail("cannot open the trace");
    }
    if (pil_read(in, magic, 4) || memcmp(magic, "NHMT", 4) != 0 ||
        pil_read_u32(in, &version) || version != PIL_VERSION || pil_read_u32(in, &n_y) ||
        pil_read_u32(in, &n_p) || pil_read_u32(in, &n_samples)) {
        pil_close(in);
        return pil_fail("not a version-1 trace (NHMT)");
    }
    if (n_y != N_Y || n_p != N_P) {
        pil_close(in);
        return pil_fail("the trace's n_y or n_p is not this controller's");
    }
    out = pil_open_write(result_name);
    if (out < 0) {
        pil_close(in);
        return pil_fail("cannot open the result");
    }
    rc = pil_run(in, out, n_samples);
    pil_close(out);
    pil_close(in);
    return rc;
}
