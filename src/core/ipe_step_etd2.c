/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_step_etd2.c - exponential time differencing, ETD2RK (Cox & Matthews, J. Comput. Phys.
 * 176, 2002; Hochbruck & Ostermann, Acta Numerica 19, 2010), the default integrator.
 *
 * Over one step the body axes are frozen at the start, R0 = R(q_n): in those (inertial) axes
 * the mass matrix M and drag D are constant, so the velocities V = (R0 v, R0 w) obey
 *   dV/dt = -A V + N(y),   A = mu M^-1 D = S diag(mu lambda) S^-1  (ipe_modes.h),
 * where N = dV/dt + A V collects everything else: gravity, buoyancy, the fluid's velocity
 * and gradient, the strain torque, the gyroscopic and coupling terms, and the change of the
 * drag with orientation within the step. Displacement and rotation P = (R0 (x - x_n), theta_b)
 * obey dP/dt = V (theta's dexp correction is O(h^3), below the method's order). In modal
 * coordinates z = S^-1 V each mode is a scalar problem with rate r = mu lambda, solved with
 * the phi-functions phi_k(-r h) of the augmented system (P, z):
 *   predictor (ETD1):  z_a = e^{-rh} z0 + h phi1 n0,   P_a = h phi1 z0 + h^2 phi2 n0
 *   corrector (ETD2):  z   = z_a + h phi2 (n_a - n0),  P   = P_a + h^2 phi3 (n_a - n0)
 * It is exact for linear drag with forcing linear in time, stable for any h (e^{-rh} < 1),
 * and for h >> tau gives the quasi-steady (inertia-free) motion plus the inertial lag. The
 * error estimate is the corrector term (the ETD1-ETD2 difference). Orientation ends as the
 * exact rotation q = exp(theta/2) (x) q_n, so |q| = 1 to rounding.
 */
#include "ipe_linalg.h"
#include "ipe_quat.h"
#include "ipe_status.h"
#include "ipe_step.h"

#include <math.h>
#include <string.h>

/* phi1(z) = (e^z - 1)/z, phi2 = (phi1 - 1)/z, phi3 = (phi2 - 1/2)/z, and e^z, for z <= 0.
 * Those recurrences cancel for small |z|: there phi3 = sum_j z^j/(j+3)! is summed (Horner,
 * constant coefficients: no division) and the others follow upwards, phi2 = 1/2 + z phi3,
 * phi1 = 1 + z phi2, e = 1 + z phi1, which for |z| < 1 loses nothing. This is the hot spot
 * of a cloud step (six modes per trial step): one expm1 or one 17-term polynomial per mode. */
static void phi123(double z, double *e, double *p1, double *p2, double *p3)
{
    if (fabs(z) < 1.0) {
        /* 1/(j+3)!, j = 0..16: the remainder is below 1/20! ~ 4e-19, 3e-18 relative. */
        static const double c[17] = {
            1.0 / 6,
            1.0 / 24,
            1.0 / 120,
            1.0 / 720,
            1.0 / 5040,
            1.0 / 40320,
            1.0 / 362880,
            1.0 / 3628800,
            1.0 / 39916800,
            1.0 / 479001600,
            1.0 / 6227020800,
            1.0 / 87178291200,
            1.0 / 1307674368000,
            1.0 / 20922789888000,
            1.0 / 355687428096000,
            1.0 / 6402373705728000,
            1.0 / 121645100408832000,
        };
        double s3 = c[16];
        for (int j = 15; j >= 0; --j) {
            s3 = s3 * z + c[j];
        }
        *p3 = s3;
        *p2 = 0.5 + z * s3;
        *p1 = 1.0 + z * *p2;
        *e = 1.0 + z * *p1;
    } else {
        /* e = 1 + expm1: absolute error below 1.2e-16, all the e z0 term needs */
        const double em1 = expm1(z);
        *e = 1.0 + em1;
        *p1 = em1 / z;
        *p2 = (*p1 - 1.0) / z;
        *p3 = (*p2 - 0.5) / z;
    }
}

/* Modal forcing n = S^-1 (R0 dV/dt) + r z at state s (velocities V_b in frozen axes). */
static int forcing(const ipe_body *b, ipe_model model, const ipe_fluid *f, const ipe_modes *md,
                   const double R0[9], const double r[6], const ipe_state *s, const double z[6],
                   double n[6])
{
    double dv[3], dw[3], acc_b[6];
    const int status = ipe_dynamics_rhs(b, model, f, s, dv, dw);
    if (status < 0) {
        return status;
    }
    ipe_mv3(R0, dv, acc_b);
    ipe_mv3(R0, dw, acc_b + 3);
    ipe_sparse6_mv(&md->Si_nz, acc_b, n);
    for (int i = 0; i < 6; ++i) {
        n[i] += r[i] * z[i];
    }
    return IPE_SUCCESS;
}

/* State at modal displacement P and modal velocity z from (x_n, q_n). */
static void assemble(const ipe_state *in, const ipe_modes *md, const double R0[9],
                     const double P[6], const double z[6], ipe_state *s)
{
    double d_b[6], V_b[6], d[3], th[3];
    ipe_sparse6_mv(&md->S_nz, P, d_b);
    ipe_sparse6_mv(&md->S_nz, z, V_b);
    ipe_mtv3(R0, d_b, d);
    ipe_mtv3(R0, d_b + 3, th);
    for (int i = 0; i < 3; ++i) {
        s->x[i] = in->x[i] + d[i];
    }
    memcpy(s->q, in->q, sizeof s->q);
    ipe_quat_rotate(s->q, th);
    ipe_mtv3(R0, V_b, s->v);
    ipe_mtv3(R0, V_b + 3, s->w);
}

/* The model is checked by ipe_step_apply (etd2 does not take IPE_MODEL_INERTIA_FREE). */
static int etd2_apply(const ipe_body *b, ipe_model model, const ipe_fluid *f, double h,
                      const ipe_state *in, ipe_state *out, ipe_error *err, ipe_counters *cnt)
{
    const ipe_modes *md = model == IPE_MODEL_DECOUPLED ? &b->modes_d : &b->modes;
    double R0[9], V0_b[6], z0[6], r[6], E[6], p1[6], p2[6], p3[6];
    ipe_quat_to_matrix(in->q, R0);
    ipe_mv3(R0, in->v, V0_b);
    ipe_mv3(R0, in->w, V0_b + 3);
    ipe_sparse6_mv(&md->Si_nz, V0_b, z0);
    for (int i = 0; i < 6; ++i) {
        r[i] = f->mu * md->lam[i];
        if (i > 0 && r[i] == r[i - 1]) {
            /* repeated rates (sorted, so adjacent): axisymmetric bodies have 2-4 distinct */
            E[i] = E[i - 1];
            p1[i] = p1[i - 1];
            p2[i] = p2[i - 1];
            p3[i] = p3[i - 1];
        } else {
            phi123(-r[i] * h, E + i, p1 + i, p2 + i, p3 + i);
        }
    }

    double n0[6], na[6], za[6], Pa[6], dn[6], z1[6], P1[6];
    int status = forcing(b, model, f, md, R0, r, in, z0, n0);
    if (cnt) {
        ++cnt->rhs;
    }
    if (status < 0) {
        return status;
    }
    for (int i = 0; i < 6; ++i) {
        za[i] = E[i] * z0[i] + h * p1[i] * n0[i];
        Pa[i] = h * p1[i] * z0[i] + h * h * p2[i] * n0[i];
    }
    ipe_state sa;
    assemble(in, md, R0, Pa, za, &sa);
    status = forcing(b, model, f, md, R0, r, &sa, za, na);
    if (cnt) {
        ++cnt->rhs;
    }
    if (status < 0) {
        return status;
    }
    for (int i = 0; i < 6; ++i) {
        dn[i] = na[i] - n0[i];
        z1[i] = za[i] + h * p2[i] * dn[i];
        P1[i] = Pa[i] + h * h * p3[i] * dn[i];
    }
    ipe_state s1;
    assemble(in, md, R0, P1, z1, &s1);
    if (err) {
        /* in the frozen body axes R0: the error norms do not depend on the frame */
        double ez[6], eP[6], e_b[6];
        for (int i = 0; i < 6; ++i) {
            ez[i] = h * p2[i] * dn[i];
            eP[i] = h * h * p3[i] * dn[i];
        }
        ipe_sparse6_mv(&md->S_nz, eP, e_b);
        memcpy(err->x, e_b, sizeof err->x);
        memcpy(err->th, e_b + 3, sizeof err->th);
        ipe_sparse6_mv(&md->S_nz, ez, e_b);
        memcpy(err->v, e_b, sizeof err->v);
        memcpy(err->w, e_b + 3, sizeof err->w);
    }
    *out = s1;
    return IPE_SUCCESS;
}

static const ipe_step_type etd2_type = {"etd2", 2, 1, 1, 0, etd2_apply};

const ipe_step_type *const ipe_step_etd2 = &etd2_type;
