/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_step_impl.h - private helpers shared by the integrators (not part of the public API).
 */
#ifndef IPE_STEP_IMPL_H
#define IPE_STEP_IMPL_H

#include "ipe_step.h"

/* Explicit Runge-Kutta tableau with at most 7 stages. b_err = b - b_hat (NULL: no estimate). */
typedef struct {
    int stages;
    double a[7][7];
    double b[7];
    const double *b_err;
} ipe_erk_tableau;

/* One explicit Runge-Kutta step on y = (x, v, q, w) in R^13: the quaternion is integrated as a
 * 4-vector and renormalised at the end, as explicit particle codes usually do. Inertia-free
 * model: y = (x, q) advance with the quasi-steady velocities, and v, w of the result are
 * those at the end point. */
int ipe_erk_apply(const ipe_erk_tableau *tab, const ipe_body *b, ipe_model model,
                  const ipe_fluid *f, double h, const ipe_state *in, ipe_state *out, ipe_error *err,
                  ipe_counters *cnt);

#endif /* IPE_STEP_IMPL_H */
