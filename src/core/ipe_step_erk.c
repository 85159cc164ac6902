/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_step_erk.c - generic explicit Runge-Kutta step used by ipe_step_rk4 and ipe_step_dopri5.
 */
#include "ipe_quat.h"
#include "ipe_status.h"
#include "ipe_step_impl.h"

#include <math.h>
#include <string.h>

enum {
    NY = 13 /* x(3) v(3) q(4) w(3) */
};

static void unpack(const double y[NY], ipe_state *s)
{
    memcpy(s->x, y, 3 * sizeof(double));
    memcpy(s->v, y + 3, 3 * sizeof(double));
    memcpy(s->q, y + 6, 4 * sizeof(double));
    memcpy(s->w, y + 10, 3 * sizeof(double));
}

static void pack(const ipe_state *s, double y[NY])
{
    memcpy(y, s->x, 3 * sizeof(double));
    memcpy(y + 3, s->v, 3 * sizeof(double));
    memcpy(y + 6, s->q, 4 * sizeof(double));
    memcpy(y + 10, s->w, 3 * sizeof(double));
}

/* dy/dt. The stage quaternion is not exactly unit: forces use q/|q| (ipe_quat_to_matrix
 * normalises) while dq/dt uses q itself, so the ODE in R^4 stays smooth. */
static int deriv(const ipe_body *b, ipe_model model, const ipe_fluid *f, const double y[NY],
                 double dy[NY])
{
    ipe_state s;
    unpack(y, &s);
    int status;
    if (model == IPE_MODEL_INERTIA_FREE) {
        double qn[4];
        memcpy(qn, s.q, sizeof qn);
        if (ipe_quat_normalise(qn) != 0) {
            return IPE_ENONFINITE;
        }
        status = ipe_dynamics_inertia_free(b, f, s.x, qn, s.v, s.w);
        memset(dy + 3, 0, 3 * sizeof(double));
        memset(dy + 10, 0, 3 * sizeof(double));
    } else {
        status = ipe_dynamics_rhs(b, model, f, &s, dy + 3, dy + 10);
    }
    if (status < 0) {
        return status;
    }
    memcpy(dy, s.v, 3 * sizeof(double));
    ipe_quat_rate(s.q, s.w, dy + 6);
    return IPE_SUCCESS;
}

int ipe_erk_apply(const ipe_erk_tableau *tab, const ipe_body *b, ipe_model model,
                  const ipe_fluid *f, double h, const ipe_state *in, ipe_state *out, ipe_error *err,
                  ipe_counters *cnt)
{
    double y0[NY], k[7][NY], y[NY];
    pack(in, y0);
    for (int i = 0; i < tab->stages; ++i) {
        for (int n = 0; n < NY; ++n) {
            double acc = 0.0;
            for (int j = 0; j < i; ++j) {
                acc += tab->a[i][j] * k[j][n];
            }
            y[n] = y0[n] + h * acc;
        }
        const int status = deriv(b, model, f, y, k[i]);
        if (cnt) {
            ++cnt->rhs;
        }
        if (status < 0) {
            return status;
        }
    }
    for (int n = 0; n < NY; ++n) {
        double acc = 0.0;
        for (int i = 0; i < tab->stages; ++i) {
            acc += tab->b[i] * k[i][n];
        }
        y[n] = y0[n] + h * acc;
    }
    ipe_state s;
    unpack(y, &s);
    if (ipe_quat_normalise(s.q) != 0) {
        return IPE_ENONFINITE;
    }
    if (model == IPE_MODEL_INERTIA_FREE) {
        const int status = ipe_dynamics_inertia_free(b, f, s.x, s.q, s.v, s.w);
        if (status < 0) {
            return status;
        }
    }
    if (err) {
        double e[NY];
        for (int n = 0; n < NY; ++n) {
            double acc = 0.0;
            if (tab->b_err) {
                for (int i = 0; i < tab->stages; ++i) {
                    acc += tab->b_err[i] * k[i][n];
                }
            }
            e[n] = h * acc;
        }
        memcpy(err->x, e, sizeof err->x);
        memcpy(err->v, e + 3, sizeof err->v);
        memcpy(err->w, e + 10, sizeof err->w);
        /* Orientation error as a lab rotation vector: 2 vec(dq (x) q*). */
        const double qc[4] = {s.q[0], -s.q[1], -s.q[2], -s.q[3]};
        double r[4];
        ipe_quat_mul(e + 6, qc, r);
        for (int i = 0; i < 3; ++i) {
            err->th[i] = 2.0 * r[i + 1];
        }
    }
    *out = s;
    return IPE_SUCCESS;
}
