/* Variable-step BDF2 over a compiled closed loop (nhm_sym.sim.bdf2 builds and loads it).
 *
 * Integrates z' = f(t, z, par) over an output grid, writing z at every grid time. The
 * loop supplies f and its dense Jacobian (column-major) through
 *     int nhm_loop_f(double t, const double *z, const double *par, double *dz);
 *     int nhm_loop_j(double t, const double *z, const double *par, double *jac);
 * which return 0 on success. States are scaled so that an absolute tolerance of 1 fits
 * every one of them; the error weight of state i is 1 / (rtol |z_i| + 1), z the last
 * accepted point, as CVODES's.
 *
 * The method: BDF2 on a variable grid (the derivative at t[n+1] of the quadratic through
 * the last three points equals f there), A-stable and L-stable, so that lightly damped
 * fast modes do not limit the step (they limit CVODES at orders 3 to 5 at the hold).
 * Two backward-Euler steps start it. Newton's matrix I - gamma J is factorized with
 * partial pivoting and reused while gamma stays within GAMMA_CHANGE of the factorized
 * one and J is refreshed every JAC_MAX_AGE steps or when Newton fails. The local error
 * of a BDF2 step is h^2 (h + hp)^2 / (2h + hp) times the third divided difference of the
 * last four points; dense output is the step's own quadratic.
 */
#include <math.h>
#include <stddef.h>

int nhm_loop_f(double t, const double *z, const double *par, double *dz);
int nhm_loop_j(double t, const double *z, const double *par, double *jac);

enum {
    NHM_BDF2_OK = 0,
    NHM_BDF2_MAX_STEPS = 1,     /* max_steps accepted steps before the grid's end */
    NHM_BDF2_STEP_TOO_SMALL = 2 /* failures drove the step below round-off of t */
};

enum { STAT_STEPS, STAT_RHS, STAT_JAC, STAT_LU, STAT_ERR_FAILS, STAT_NEWTON_FAILS, STAT_N };

#define NEWTON_ITERS 4
#define NEWTON_TOL 0.2     /* Newton's last correction, weighted norm (1 is the error test):
                              * it enters the error estimate with a weight of about 0.2 */
#define GAMMA_CHANGE 0.3   /* refactorize when gamma moved this much, relative */
#define JAC_MAX_AGE 50     /* steps a Jacobian is kept while Newton converges */
#define SAFETY 0.8         /* on the step size from the error estimate */
#define GROW_MIN 2.0       /* a step grows only by doubling: fewer refactorizations and
                            * error test failures than a smooth growth (measured) */
#define GROW_MAX 2.0       /* below 1 + sqrt(2): variable-step BDF2's zero-stability bound */
#define SHRINK_MIN 0.2
#define NEWTON_SHRINK 0.25

/* The weighted RMS norm of e, ewt the weights (set once a step: no division per state) */
static double wrms(int n, const double *restrict e, const double *restrict ewt)
{
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
        double w = e[i] * ewt[i];
        s += w * w;
    }
    return sqrt(s / n);
}

static void weights(int n, const double *restrict y, double rtol, double *restrict ewt)
{
    for (int i = 0; i < n; ++i) ewt[i] = 1.0 / (rtol * fabs(y[i]) + 1.0);
}

static int all_finite(int n, const double *v)
{
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += 0.0 * v[i]; /* NaN or inf anywhere makes s NaN */
    return s == 0.0;
}

int nhm_bdf2_lu_factor(int n, double *a, int *piv);
void nhm_bdf2_lu_solve(int n, const double *restrict a, const int *restrict piv,
                       double *restrict b);

/* LU with partial pivoting of the column-major n x n matrix a, in place; 0 if singular.
 * Exported with the solve below so that tests check them against an independent solver. */
int nhm_bdf2_lu_factor(int n, double *a, int *piv)
{
    for (int k = 0; k < n; ++k) {
        int p = k;
        double big = fabs(a[k + k * n]);
        for (int i = k + 1; i < n; ++i) {
            if (fabs(a[i + k * n]) > big) {
                big = fabs(a[i + k * n]);
                p = i;
            }
        }
        if (!(big > 0.0)) return 0;
        piv[k] = p;
        if (p != k) {
            for (int j = 0; j < n; ++j) {
                double tmp = a[k + j * n];
                a[k + j * n] = a[p + j * n];
                a[p + j * n] = tmp;
            }
        }
        double inv = 1.0 / a[k + k * n];
        for (int i = k + 1; i < n; ++i) a[i + k * n] *= inv;
        for (int j = k + 1; j < n; ++j) {
            double akj = a[k + j * n];
            if (akj != 0.0) {
                for (int i = k + 1; i < n; ++i) a[i + j * n] -= a[i + k * n] * akj;
            }
        }
    }
    return 1;
}

/* Solve (LU) x = b in place, a and piv from nhm_bdf2_lu_factor. */
void nhm_bdf2_lu_solve(int n, const double *restrict a, const int *restrict piv,
                       double *restrict b)
{
    /* every row swap first: the factorization swapped whole rows, L's columns included */
    for (int k = 0; k < n; ++k) {
        if (piv[k] != k) {
            double tmp = b[k];
            b[k] = b[piv[k]];
            b[piv[k]] = tmp;
        }
    }
    for (int k = 0; k < n; ++k) {
        for (int i = k + 1; i < n; ++i) b[i] -= a[i + k * n] * b[k];
    }
    for (int k = n - 1; k >= 0; --k) {
        b[k] /= a[k + k * n];
        for (int i = 0; i < k; ++i) b[i] -= a[i + k * n] * b[k];
    }
}

/* The quadratic through (t0, y0), (t1, y1), (t2, y2) at t, into out. */
static void quadratic(int n, double t, double t0, const double *y0, double t1, const double *y1,
                      double t2, const double *y2, double *out)
{
    double l0 = (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2));
    double l1 = (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2));
    double l2 = (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
    for (int i = 0; i < n; ++i) out[i] = l0 * y0[i] + l1 * y1[i] + l2 * y2[i];
}

/* Integrate from z0 at grid[0] over grid[1..n_grid-1] (increasing).
 *
 * out: n_grid x n, row k the state at grid[k] (row 0 is z0). work: 10 n + 2 n^2 doubles;
 * piv: n ints; stats: STAT_N longs (steps, rhs, jac, lu, error-test and Newton failures).
 * *n_done: grid rows written. Returns NHM_BDF2_OK or why it stopped short.
 */
int nhm_bdf2_run(int n, const double *z0, const double *par, const double *grid, int n_grid,
                 double rtol, long max_steps, double *out, double *work, int *piv, long *stats,
                 int *n_done)
{
    double *hist[4];                 /* the last accepted points, newest last */
    double th[4];
    for (int k = 0; k < 4; ++k) hist[k] = work + k * n;
    double *yp = work + 4 * n, *y = work + 5 * n, *fy = work + 6 * n, *dl = work + 7 * n;
    double *f0 = work + 8 * n, *ewt = work + 9 * n, *jac = work + 10 * n, *lu = jac + n * n;
    double *dvec = f0; /* f0 serves the first step only; dvec the BDF2 steps */
    for (int k = 0; k < STAT_N; ++k) stats[k] = 0;
    int m = 1;                       /* points in hist */
    for (int i = 0; i < n; ++i) {
        hist[0][i] = z0[i];
        out[i] = z0[i];
    }
    th[0] = grid[0];
    *n_done = 1;
    double tend = grid[n_grid - 1];
    if (n_grid < 2) return NHM_BDF2_OK;

    /* first step: the Euler step whose weighted size is 1 % of the tolerance */
    if (nhm_loop_f(th[0], hist[0], par, fy) != 0 || !all_finite(n, fy))
        return NHM_BDF2_STEP_TOO_SMALL;
    stats[STAT_RHS]++;
    for (int i = 0; i < n; ++i) f0[i] = fy[i];
    weights(n, hist[0], rtol, ewt);
    double nf = wrms(n, fy, ewt);
    double h = grid[1] - grid[0];
    if (nf > 0.0 && 0.01 / nf < h) h = 0.01 / nf;

    int have_jac = 0, have_lu = 0, jac_age = 0, hold_growth = 0;
    double gamma_lu = 0.0, crate = 1.0;
    int k_out = 1;
    while (th[m - 1] < tend) {
        double tn = th[m - 1], *yn = hist[m - 1];
        if (tn + h > tend || tend - (tn + h) < 1e-3 * h) h = tend - tn;
        if (!(h > 16.0 * 2.220446049250313e-16 * fmax(1.0, fabs(tn))))
            return NHM_BDF2_STEP_TOO_SMALL;
        if (stats[STAT_STEPS] >= max_steps) return NHM_BDF2_MAX_STEPS;
        double t1 = tn + h;
        int order = m < 3 ? 1 : 2;
        double gamma, c = 0.0, hp = 0.0;
        if (order == 1) {
            gamma = h;
            if (m == 1) {
                for (int i = 0; i < n; ++i) yp[i] = yn[i] + h * f0[i];
            } else {
                double s = h / (tn - th[m - 2]);
                for (int i = 0; i < n; ++i) yp[i] = yn[i] + s * (yn[i] - hist[m - 2][i]);
            }
        } else {
            hp = tn - th[m - 2];
            c = 1.0 / h + 1.0 / (h + hp);
            gamma = 1.0 / c;
            quadratic(n, t1, th[m - 3], hist[m - 3], th[m - 2], hist[m - 2], tn, yn, yp);
            double dc = h / (hp * (h + hp));
            for (int i = 0; i < n; ++i) dvec[i] = (yn[i] - hist[m - 2][i]) * dc;
        }
        if (!have_jac || jac_age >= JAC_MAX_AGE) {
            stats[STAT_JAC]++;
            if (nhm_loop_j(t1, yp, par, jac) != 0 || !all_finite(n * n, jac)) {
                h *= NEWTON_SHRINK;
                hold_growth = 1;
                have_jac = 0;
                continue;
            }
            have_jac = 1;
            jac_age = 0;
            have_lu = 0;
        }
        if (!have_lu || fabs(gamma / gamma_lu - 1.0) > GAMMA_CHANGE) {
            stats[STAT_LU]++;
            for (int i = 0; i < n * n; ++i) lu[i] = -gamma * jac[i];
            for (int i = 0; i < n; ++i) lu[i + i * n] += 1.0;
            have_lu = nhm_bdf2_lu_factor(n, lu, piv);
            gamma_lu = gamma;
            crate = 1.0; /* a new matrix: Newton's rate so far says nothing of it */
            if (!have_lu) {
                h *= NEWTON_SHRINK;
                hold_growth = 1;
                continue;
            }
        }
        /* Newton on R(y) = (y - yn)/h - f (order 1) or c (y - yn) - d - f (order 2),
         * d = (yn - y[n-1]) / hp * h / (h + hp); corrections solve (I - gamma J) dl = -gamma R */
        double cr = order == 1 ? 1.0 / h : c;
        if (order == 1) {
            for (int i = 0; i < n; ++i) dvec[i] = 0.0;
        }
        for (int i = 0; i < n; ++i) y[i] = yp[i];
        int converged = 0;
        double delp = 0.0;
        for (int it = 0; it < NEWTON_ITERS; ++it) {
            stats[STAT_RHS]++;
            if (nhm_loop_f(t1, y, par, fy) != 0 || !all_finite(n, fy)) break;
            for (int i = 0; i < n; ++i) dl[i] = -gamma * (cr * (y[i] - yn[i]) - dvec[i] - fy[i]);
            nhm_bdf2_lu_solve(n, lu, piv, dl);
            for (int i = 0; i < n; ++i) y[i] += dl[i];
            double del = wrms(n, dl, ewt);
            if (it > 0) crate = fmax(0.3 * crate, del / delp);
            if (del * fmin(1.0, crate) <= NEWTON_TOL) {
                converged = all_finite(n, y);
                break;
            }
            if (it > 0 && del > 2.0 * delp) break; /* diverging */
            delp = del;
        }
        ++jac_age;
        if (!converged) {
            stats[STAT_NEWTON_FAILS]++;
            hold_growth = 1;
            if (jac_age > 1) {
                have_jac = 0; /* an old Jacobian: refresh it, same step */
            } else {
                h *= NEWTON_SHRINK;
            }
            continue;
        }
        /* the local error estimate and its order */
        double err, q;
        if (order == 1) {
            for (int i = 0; i < n; ++i) dl[i] = 0.5 * (y[i] - yp[i]);
            q = 2.0;
        } else {
            double ta = th[m - 3], tb = th[m - 2];
            double k3 = h * h * (h + hp) * (h + hp) / (2.0 * h + hp);
            /* the divided differences' denominators, inverted once */
            double i10 = 1.0 / (t1 - tn), i11 = 1.0 / (tn - tb), i12 = 1.0 / (tb - ta);
            double i20 = 1.0 / (t1 - tb), i21 = 1.0 / (tn - ta), k30 = k3 / (t1 - ta);
            const double *y1 = hist[m - 2], *y0 = hist[m - 3];
            for (int i = 0; i < n; ++i) {
                double d10 = (y[i] - yn[i]) * i10;
                double d11 = (yn[i] - y1[i]) * i11;
                double d12 = (y1[i] - y0[i]) * i12;
                dl[i] = k30 * ((d10 - d11) * i20 - (d11 - d12) * i21);
            }
            q = 3.0;
        }
        err = wrms(n, dl, ewt);
        if (!(err <= 1.0)) {
            stats[STAT_ERR_FAILS]++;
            hold_growth = 1;
            h *= isfinite(err) ? fmax(SHRINK_MIN, SAFETY * pow(err, -1.0 / q)) : SHRINK_MIN;
            continue;
        }
        stats[STAT_STEPS]++;
        /* dense output over (tn, t1] */
        while (k_out < n_grid && grid[k_out] <= t1) {
            double *row = out + (size_t)k_out * n;
            if (order == 1) {
                double s = (grid[k_out] - tn) / h;
                for (int i = 0; i < n; ++i) row[i] = yn[i] + s * (y[i] - yn[i]);
            } else {
                quadratic(n, grid[k_out], th[m - 2], hist[m - 2], tn, yn, t1, y, row);
            }
            ++k_out;
        }
        *n_done = k_out;
        /* shift the history: the oldest row's storage takes the new point */
        if (m == 4) {
            double *old = hist[0];
            for (int k = 0; k < 3; ++k) {
                hist[k] = hist[k + 1];
                th[k] = th[k + 1];
            }
            hist[3] = old;
            m = 3;
        }
        for (int i = 0; i < n; ++i) hist[m][i] = y[i];
        weights(n, y, rtol, ewt);
        th[m] = t1;
        ++m;
        if (m <= 2) continue; /* the start keeps its first step size */
        double fac = err > 0.0 ? fmin(GROW_MAX, fmax(SHRINK_MIN, SAFETY * pow(err, -1.0 / q)))
                               : GROW_MAX;
        if (hold_growth) {
            fac = fmin(fac, 1.0);
            hold_growth = 0;
        }
        if (fac < 1.0 || fac >= GROW_MIN) h *= fac;
    }
    return NHM_BDF2_OK;
}
