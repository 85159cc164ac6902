/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_scales.h - response times, Stokes and Reynolds numbers, and the choice of the
 * cheapest adequate model ("model no more than a scene needs").
 */
#ifndef IPE_SCALES_H
#define IPE_SCALES_H

#include "ipe_body.h"
#include "ipe_dynamics.h"
#include "ipe_fluid.h"
#include "ipe_state.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double tau_p;    /* Stokes time of the volume-equivalent sphere, rho_p d_eq^2/(18 mu) [s] */
    double tau_max;  /* slowest relaxation time of the coupled drag system [s] */
    double tau_min;  /* fastest relaxation time [s] (sets the explicit stability limit) */
    double tau_t[3]; /* translational response times m/(pi mu a3 K_i) along body axes [s] */
    double tau_r[3]; /* rotational response times J_G,ii/(mu cr_i) [s] */
    double v_settle; /* inertia-free settling speed, long axis along g [m s^-1] */
} ipe_scales;

/* Response times of body b in fluid f (mu > 0, IPE_EINVAL otherwise). */
int ipe_scales_compute(const ipe_body *b, const ipe_fluid *f, ipe_scales *out);

/* Stokes number Stk = rho_p d_eq^2 u0 / (18 mu L0) (Eq. 13), rho_p = m/V the body's mean
 * density, mu > 0 [Pa s], u0 [m s^-1] and L0 [m] the flow's velocity and length scales. */
double ipe_scales_stokes(const ipe_body *b, double mu, double u0, double L0);

/* Terminal velocity d_eq^2 (rho - f->rho) |f->g| / (18 f->mu) (Eq. 14) [m s^-1] of a sphere
 * of b's volume-equivalent diameter and density rho [kg m^-3]: b->rho_p for the sphere of b's
 * mass, b->p.rho_e for the homogeneous particle whose v_t scales t_hat = t v_t / d_eq
 * (doc/model.md §6). Needs f->mu > 0. */
double ipe_scales_sphere_terminal_velocity(const ipe_body *b, double rho, const ipe_fluid *f);

/* Particle Reynolds number Re_p = rho |u(x_G) - v_G| d_eq / mu of state s in fluid f, u(x_G)
 * the linear extension of the sample (ipe_fluid_velocity): the slip that Stokes drag (Eq. 35)
 * assumes creeping, measured on the volume-equivalent sphere as drag correlations for
 * non-spherical particles do (doc/model.md §3). 0 in vacuum (mu = 0). */
double ipe_scales_reynolds(const ipe_body *b, const ipe_fluid *f, const ipe_state *s);

/* A fixed log-spaced histogram of Re_p (the same bins for every caller and processor, so that
 * counts add exactly): bin 0 holds [0, IPE_RE_LOW), bins 1 .. IPE_RE_BINS - 2 are
 * IPE_RE_PER_DECADE per decade from IPE_RE_LOW, the last bin holds the rest. */
#define IPE_RE_PER_DECADE 16
#define IPE_RE_LOW        1e-6
#define IPE_RE_BINS       (2 + 12 * IPE_RE_PER_DECADE) /* up to 1e6 */

/* The bin of re >= 0 (a NaN goes to the last bin). */
int ipe_scales_reynolds_bin(double re);

/* The upper edge of bin k [-] (INFINITY for the last bin). */
double ipe_scales_reynolds_bin_upper(int k);

/* The p-quantile (0 < p <= 1) of the values counted in hist[IPE_RE_BINS], whose largest is
 * re_max: the upper edge of the bin that holds the ceil(p n)-th smallest value, or re_max if
 * smaller, so an upper bound within one bin (10^(1/IPE_RE_PER_DECADE) = 1.155) of the exact
 * quantile. 0 if hist is empty. */
double ipe_scales_reynolds_quantile(const long hist[IPE_RE_BINS], double re_max, double p);

/* The cheapest model whose estimated relative error is below tol for a scene whose fastest
 * fluid time scale is t_scale [s] (the flow time step, or 1/|L|): the inertia-free model
 * errs by about tau_max / t_scale, so it is chosen when tau_max <= tol t_scale, else
 * IPE_MODEL_COUPLED. *err_est receives tau_max / t_scale (may be NULL). */
int ipe_scales_select_model(const ipe_body *b, const ipe_fluid *f, double t_scale, double tol,
                            ipe_model *model, double *err_est);

#ifdef __cplusplus
}
#endif

#endif /* IPE_SCALES_H */
