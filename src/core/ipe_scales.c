/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_scales.c - response times, Stokes and Reynolds numbers and model choice (see ipe_scales.h).
 */
#include "ipe_scales.h"

#include "ipe_linalg.h"
#include "ipe_status.h"

#include <math.h>

int ipe_scales_compute(const ipe_body *b, const ipe_fluid *f, ipe_scales *out)
{
    if (!(f->mu > 0.0) || !isfinite(f->mu)) {
        return IPE_EINVAL; /* no response time without viscosity */
    }
    const double mu = f->mu;
    ipe_scales s;
    s.tau_p = b->rho_p * b->d_eq * b->d_eq / (18.0 * mu);
    /* The slowest and fastest modes of the coupled drag system (ipe_modes.h). */
    s.tau_max = 1.0 / (mu * b->modes.lam[0]);
    s.tau_min = 1.0 / (mu * b->modes.lam[5]);
    for (int i = 0; i < 3; ++i) {
        s.tau_t[i] = b->m / (mu * b->Dt_b[i]);
        s.tau_r[i] = b->JG_b[4 * i] / (mu * b->cr_b[i]);
    }
    s.v_settle = (b->m - f->rho * b->V) * sqrt(ipe_dot3(f->g, f->g)) / (mu * b->Dt_b[0]);
    *out = s;
    return IPE_SUCCESS;
}

double ipe_scales_stokes(const ipe_body *b, double mu, double u0, double L0)
{
    return b->rho_p * b->d_eq * b->d_eq * u0 / (18.0 * mu * L0);
}

double ipe_scales_reynolds(const ipe_body *b, const ipe_fluid *f, const ipe_state *s)
{
    if (!(f->mu > 0.0)) {
        return 0.0;
    }
    double u[3];
    ipe_fluid_velocity(f, s->x, u);
    for (int i = 0; i < 3; ++i) {
        u[i] -= s->v[i];
    }
    return f->rho * sqrt(ipe_dot3(u, u)) * b->d_eq / f->mu;
}

int ipe_scales_reynolds_bin(double re)
{
    if (re < IPE_RE_LOW) {
        return 0;
    }
    const double k = 1.0 + floor(IPE_RE_PER_DECADE * log10(re / IPE_RE_LOW));
    return k < IPE_RE_BINS - 1 ? (int)k : IPE_RE_BINS - 1; /* NaN fails k < ... */
}

double ipe_scales_reynolds_bin_upper(int k)
{
    return k >= IPE_RE_BINS - 1 ? INFINITY : IPE_RE_LOW * pow(10.0, (double)k / IPE_RE_PER_DECADE);
}

double ipe_scales_reynolds_quantile(const long hist[IPE_RE_BINS], double re_max, double p)
{
    long n = 0;
    for (int k = 0; k < IPE_RE_BINS; ++k) {
        n += hist[k];
    }
    if (n == 0) {
        return 0.0;
    }
    const long rank = (long)ceil(p * (double)n); /* 1-based rank of the quantile */
    long below = 0;
    int k = 0;
    for (; k < IPE_RE_BINS - 1; ++k) {
        below += hist[k];
        if (below >= rank) {
            break;
        }
    }
    const double upper = ipe_scales_reynolds_bin_upper(k);
    return upper < re_max ? upper : re_max;
}

double ipe_scales_sphere_terminal_velocity(const ipe_body *b, double rho, const ipe_fluid *f)
{
    return b->d_eq * b->d_eq * (rho - f->rho) * sqrt(ipe_dot3(f->g, f->g)) / (18.0 * f->mu);
}

int ipe_scales_select_model(const ipe_body *b, const ipe_fluid *f, double t_scale, double tol,
                            ipe_model *model, double *err_est)
{
    ipe_scales s;
    if (!(t_scale > 0.0) || !(tol > 0.0) || !isfinite(t_scale) || !isfinite(tol)) {
        return IPE_EINVAL;
    }
    if (!(f->mu > 0.0)) {
        /* Vacuum: nothing relaxes, only the inertial model is meaningful. */
        *model = IPE_MODEL_COUPLED;
        if (err_est) {
            *err_est = INFINITY;
        }
        return IPE_SUCCESS;
    }
    const int status = ipe_scales_compute(b, f, &s);
    if (status != IPE_SUCCESS) {
        return status;
    }
    /* The inertia-free model's leading error is the lag of the velocity behind its quasi-
     * steady value, tau times the rate of change of that value: relative error tau/t_scale. */
    const double e = s.tau_max / t_scale;
    *model = e <= tol ? IPE_MODEL_INERTIA_FREE : IPE_MODEL_COUPLED;
    if (err_est) {
        *err_est = e;
    }
    return IPE_SUCCESS;
}
