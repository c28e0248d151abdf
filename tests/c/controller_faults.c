/* Fault harness for the generated stateful controllers (issue 30), driven by
 * tests/test_controller_update.py.
 *
 *     controller_faults CASES
 *
 * Built once per controller and real type (with -DNHM_REAL_FLOAT for float), with
 * controller_table.h, which the test writes from the controller's header:
 *     #include "<prefix>.h"
 *     typedef <prefix>_t ctl_t;
 *     #define CTL_INIT <prefix>_init, CTL_STEP <prefix>_step
 *     #define CTL_NP, CTL_NY, CTL_NU, CTL_ND   the header's P, Y, U, DHAT sizes
 *
 * CASES is text, whitespace-separated numbers as strtod reads them (hex floats, inf,
 * nan): p[CTL_NP] dt rate y0[CTL_NY], then operations, each a letter and its numbers:
 *     W k y[CTL_NY] s    k valid samples (y, setpoint s) to both the controller and its
 *                        twin: each must return NHM_OK on both, with bit-identical
 *                        commands and structs afterwards
 *     B status y s       a sample refused: the controller alone gets it; it must return
 *                        `status`, write u = 0 over a prefilled nonzero u, and leave the
 *                        struct's bytes as they were (memcmp)
 *     E c[CTL_ND]        put each estimate of both at its bound: c = -1 lower, +1 upper,
 *                        0 as it is (what the update would reach by clamping)
 * After every accepted sample the committed reference, estimates and command must be
 * finite: a step never commits a non-finite value. Each violation is printed; one line
 * "statuses ..." lists the status of every sample the controller got; the exit status is
 * 1 if there was a violation, 2 on bad usage or a bad case file. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controller_table.h"

static long violations = 0;

static void violation(long op, const char *what)
{
    ++violations;
    if (violations <= 50) {
        fprintf(stderr, "operation %ld: %s\n", op, what);
    }
}

static real read_real(FILE *f)
{
    char token[128];
    char *end;
    double v;
    if (fscanf(f, "%127s", token) != 1) {
        fprintf(stderr, "case file ends early\n");
        exit(2);
    }
    v = strtod(token, &end);
    if (*end != '\0') {
        fprintf(stderr, "not a number: %s\n", token);
        exit(2);
    }
    return (real)v;
}

static void read_sample(FILE *f, real y[CTL_NY], real *setpoint)
{
    int i;
    for (i = 0; i < CTL_NY; ++i) {
        y[i] = read_real(f);
    }
    *setpoint = read_real(f);
}

/* x - x == 0 is false for NaN and +-Inf */
static int finite_all(const real *x, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!(x[i] - x[i] == 0)) {
            return 0;
        }
    }
    return 1;
}

static void check_committed(long op, const ctl_t *ctl)
{
    if (!finite_all(ctl->ref, (int)(sizeof ctl->ref / sizeof ctl->ref[0])) ||
        !finite_all(ctl->dhat, CTL_ND) || !finite_all(ctl->u, CTL_NU)) {
        violation(op, "an accepted sample committed a non-finite reference, estimate or command");
    }
}

int main(int argc, char **argv)
{
    ctl_t ctl, twin, saved;
    real p[CTL_NP], y[CTL_NY], u[CTL_NU], u_twin[CTL_NU], dt, rate, setpoint;
    FILE *f;
    long op = 0;
    int i, status;
    char kind;
    if (argc != 2 || (f = fopen(argv[1], "r")) == NULL) {
        fprintf(stderr, "usage: controller_faults CASES\n");
        return 2;
    }
    for (i = 0; i < CTL_NP; ++i) {
        p[i] = read_real(f);
    }
    dt = read_real(f);
    rate = read_real(f);
    for (i = 0; i < CTL_NY; ++i) {
        y[i] = read_real(f);
    }
    memset(&ctl, 0, sizeof ctl);
    memset(&twin, 0, sizeof twin);
    status = CTL_INIT(&ctl, p, dt, rate, y);
    if (status != NHM_OK || CTL_INIT(&twin, p, dt, rate, y) != NHM_OK) {
        fprintf(stderr, "init failed: status %d\n", status);
        return 2;
    }
    printf("statuses");
    while (fscanf(f, " %c", &kind) == 1) {
        ++op;
        if (kind == 'W') {
            long k, n = (long)read_real(f);
            read_sample(f, y, &setpoint);
            for (k = 0; k < n; ++k) {
                status = CTL_STEP(&ctl, y, setpoint, u);
                printf(" %d", status);
                if (status != NHM_OK || CTL_STEP(&twin, y, setpoint, u_twin) != NHM_OK) {
                    violation(op, "a valid sample was refused");
                    break;
                }
                if (memcmp(u, u_twin, sizeof u) != 0 || memcmp(&ctl, &twin, sizeof ctl) != 0) {
                    violation(op, "after a valid sample the controller differs from its twin");
                    break;
                }
                check_committed(op, &ctl);
            }
        } else if (kind == 'B') {
            int expected = (int)read_real(f);
            read_sample(f, y, &setpoint);
            for (i = 0; i < CTL_NU; ++i) {
                u[i] = (real)1.0;
            }
            memcpy(&saved, &ctl, sizeof ctl);
            status = CTL_STEP(&ctl, y, setpoint, u);
            printf(" %d", status);
            if (status != expected) {
                violation(op, "a refused sample returned another status");
            }
            if (status == NHM_OK) {
                check_committed(op, &ctl);
                continue;
            }
            if (memcmp(&saved, &ctl, sizeof ctl) != 0) {
                violation(op, "a refused sample changed the struct");
            }
            for (i = 0; i < CTL_NU; ++i) {
                if (u[i] != (real)0.0) {
                    violation(op, "a refused sample did not write the safe command u = 0");
                }
            }
        } else if (kind == 'E') {
            for (i = 0; i < CTL_ND; ++i) {
                real c = read_real(f);
                if (c < 0) {
                    ctl.dhat[i] = twin.dhat[i] = ctl.lower[i];
                } else if (c > 0) {
                    ctl.dhat[i] = twin.dhat[i] = ctl.upper[i];
                }
            }
        } else {
            fprintf(stderr, "unknown operation %c\n", kind);
            return 2;
        }
    }
    printf("\n");
    fclose(f);
    return violations != 0;
}
