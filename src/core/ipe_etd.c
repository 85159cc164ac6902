/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_etd.c - frame, phi-functions, forcing and assembly shared by etd2 and etd3
 * (ipe_etd_impl.h).
 */
#include "ipe_etd_impl.h"

#include "ipe_linalg.h"
#include "ipe_quat.h"
#include "ipe_status.h"

#include <math.h>
#include <string.h>

void ipe_etd_frame_init(ipe_etd_frame *fr, const ipe_body *b, ipe_model model, const ipe_fluid *f,
                        const ipe_state *in, double z0[6])
{
    fr->md = model == IPE_MODEL_DECOUPLED ? &b->modes_d : &b->modes;
    ipe_quat_to_matrix(in->q, fr->R0);
    const double *R0 = fr->R0, *L = f->L;
    ipe_mv3(R0, f->g, fr->g0);
    ipe_mv3(R0, in->v, fr->V0);
    ipe_mv3(R0, in->w, fr->V0 + 3);
    ipe_sparse6_mv(&fr->md->Si_nz, fr->V0, z0);
    for (int i = 0; i < 6; ++i) {
        fr->r[i] = f->mu * fr->md->lam[i];
    }
    /* zero iff every entry is (a NaN or Inf takes the general path) */
    const double sum_abs = fabs(L[0]) + fabs(L[1]) + fabs(L[2]) + fabs(L[3]) + fabs(L[4]) +
                           fabs(L[5]) + fabs(L[6]) + fabs(L[7]) + fabs(L[8]);
    fr->grad = sum_abs != 0.0;
    if (fr->grad) {
        double u[3];
        ipe_fluid_velocity(f, in->x, u);
        ipe_mv3(R0, u, fr->U0);
    } else {
        ipe_mv3(R0, f->u, fr->U0); /* uniform: u(x) = u */
    }
    if (fr->grad) {
        double T[9]; /* R0 L */
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                T[3 * i + j] =
                    R0[3 * i] * L[j] + R0[3 * i + 1] * L[3 + j] + R0[3 * i + 2] * L[6 + j];
            }
        }
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                fr->Lf[3 * i + j] = T[3 * i] * R0[3 * j] + T[3 * i + 1] * R0[3 * j + 1] +
                                    T[3 * i + 2] * R0[3 * j + 2];
            }
        }
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                fr->Df[3 * i + j] = 0.5 * (fr->Lf[3 * i + j] + fr->Lf[3 * j + i]);
            }
        }
        const double *A = fr->Lf;
        fr->Omf[0] = 0.5 * (A[7] - A[5]);
        fr->Omf[1] = 0.5 * (A[2] - A[6]);
        fr->Omf[2] = 0.5 * (A[3] - A[1]);
    }
}

/* phi1(z) = (e^z - 1)/z, phi2 = (phi1 - 1)/z, phi3 = (phi2 - 1/2)/z, and e^z, for z <= 0.
 * Those recurrences cancel for small |z|: there phi3 = sum_j z^j/(j+3)! is summed (Horner,
 * constant coefficients: no division) and the others follow upwards, phi2 = 1/2 + z phi3,
 * phi1 = 1 + z phi2, e = 1 + z phi1, which for |z| < 1 loses nothing. For z <= -1, e^z - 1
 * does not cancel (|e^z - 1| >= 0.63), so exp, cheaper than expm1, is as accurate; below
 * z = -42, e^z < 6e-19 is below half an ulp of 1 and of e^z z0 against z0, and is taken as 0
 * (the usual case for h >> tau: no exp at all). */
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
        const double ez = z < -42.0 ? 0.0 : exp(z), iz = 1.0 / z;
        *e = ez;
        *p1 = (ez - 1.0) * iz;
        *p2 = (*p1 - 1.0) * iz;
        *p3 = (*p2 - 0.5) * iz;
    }
}

/* The same for the translation model's one rate; phi123 itself stays static so that the
 * coupled step's per-mode loop inlines it (the call cost 56 instructions per sub-step). */
void ipe_etd_phi_scalar(double z, double *e, double *p1, double *p2, double *p3)
{
    phi123(z, e, p1, p2, p3);
}

void ipe_etd_phi_eval(const ipe_etd_frame *fr, double ch, ipe_etd_phi *ph)
{
    const unsigned char *first = fr->md->first;
    for (int i = 0; i < 6; ++i) {
        const int j = first[i];
        if (j < i) {
            /* a repeated rate (axisymmetric bodies have 2-4 distinct) */
            ph->e[i] = ph->e[j];
            ph->p1[i] = ph->p1[j];
            ph->p2[i] = ph->p2[j];
            ph->p3[i] = ph->p3[j];
        } else {
            phi123(-fr->r[i] * ch, ph->e + i, ph->p1 + i, ph->p2 + i, ph->p3 + i);
        }
    }
}

int ipe_etd_forcing(const ipe_etd_frame *fr, const ipe_body *b, ipe_model model, const ipe_fluid *f,
                    const ipe_state *s, const double Rs[9], const double z[6], double n[6])
{
    double acc[6];
    int status;
    if (!Rs) {
        /* the step's start: its body axes are the frozen ones */
        status = ipe_dynamics_rhs_b(b, model, f, s, fr->R0, fr->g0, acc, acc + 3);
    } else {
        double g_b[3], a_b[6], lab[3];
        ipe_mv3(Rs, f->g, g_b);
        status = ipe_dynamics_rhs_b(b, model, f, s, Rs, g_b, a_b, a_b + 3);
        ipe_mtv3(Rs, a_b, lab);
        ipe_mv3(fr->R0, lab, acc);
        ipe_mtv3(Rs, a_b + 3, lab);
        ipe_mv3(fr->R0, lab, acc + 3);
    }
    if (status < 0) {
        return status;
    }
    ipe_sparse6_mv(&fr->md->Si_nz, acc, n);
    for (int i = 0; i < 6; ++i) {
        n[i] += fr->r[i] * z[i];
    }
    return IPE_SUCCESS;
}

int ipe_etd_forcing_pv(const ipe_etd_frame *fr, const ipe_body *b, ipe_model model,
                       const ipe_fluid *f, const ipe_state *in, const double PV[12],
                       const double z[6], double n[6])
{
    if (model == IPE_MODEL_BARYCENTRE) {
        if (!PV) {
            return ipe_etd_forcing(fr, b, model, f, in, NULL, z, n);
        }
        ipe_state s;
        double Rs[9];
        ipe_etd_assemble(fr, in, PV, 0, &s, Rs);
        return ipe_etd_forcing(fr, b, model, f, &s, Rs, z, n);
    }
    const double *vf = PV ? PV + 6 : fr->V0, *wf = PV ? PV + 9 : fr->V0 + 3;
    double rel[3];
    for (int i = 0; i < 3; ++i) {
        rel[i] = fr->U0[i] - vf[i];
    }
    if (PV && fr->grad) {
        double du[3]; /* the linear fluid at the stage's displacement */
        ipe_mv3(fr->Lf, PV, du);
        for (int i = 0; i < 3; ++i) {
            rel[i] += du[i];
        }
    }
    ipe_loads_b lb;
    double acc[6];
    int status;
    if (!PV) {
        /* the start: its body axes are the frozen ones, e'_i the unit vectors */
        const double zero[3] = {0.0, 0.0, 0.0};
        ipe_force_hydro_b(b, f->mu, rel, wf, fr->grad ? fr->Omf : zero, fr->grad ? fr->Df[1] : 0.0,
                          fr->grad ? fr->Df[2] : 0.0, &lb);
        status = ipe_dynamics_accel_b(b, model, f, &lb, fr->g0, acc, acc + 3);
    } else {
        double e[4], Q[9], rel_b[3], w_b[3], g_b[3], Om_b[3] = {0.0, 0.0, 0.0}, a_b[6];
        double d12 = 0.0, d13 = 0.0;
        ipe_quat_exp(PV + 3, e);
        ipe_quat_to_matrix_unit(e, Q);
        ipe_mv3(Q, rel, rel_b);
        ipe_mv3(Q, wf, w_b);
        ipe_mv3(Q, fr->g0, g_b);
        if (fr->grad) {
            /* the stage's body axes e'_i are the rows of Q in frozen coordinates */
            double de1[3];
            ipe_mv3(Q, fr->Omf, Om_b);
            ipe_mv3(fr->Df, Q, de1);
            d12 = ipe_dot3(de1, Q + 3);
            d13 = ipe_dot3(de1, Q + 6);
        }
        ipe_force_hydro_b(b, f->mu, rel_b, w_b, Om_b, d12, d13, &lb);
        status = ipe_dynamics_accel_b(b, model, f, &lb, g_b, a_b, a_b + 3);
        ipe_mtv3(Q, a_b, acc);
        ipe_mtv3(Q, a_b + 3, acc + 3);
    }
    if (status < 0) {
        return status;
    }
    double m[6];
    ipe_sparse6_mv(&fr->md->Si_nz, acc, m);
    for (int i = 0; i < 6; ++i) {
        n[i] = m[i] + fr->r[i] * z[i];
    }
    return IPE_SUCCESS;
}

void ipe_etd_assemble(const ipe_etd_frame *fr, const ipe_state *in, const double PV[12], int unit,
                      ipe_state *s, double Rs[9])
{
    double d[3], e[4];
    ipe_mtv3(fr->R0, PV, d);
    for (int i = 0; i < 3; ++i) {
        s->x[i] = in->x[i] + d[i];
    }
    /* exp(theta/2) (x) q_n = q_n (x) exp(theta_f/2), theta_f = R0 theta: the rotation vector
     * stays in the frozen axes */
    ipe_quat_exp(PV + 3, e);
    ipe_quat_mul(in->q, e, s->q);
    if (unit) {
        /* One Newton step towards |q| = 1, q (3 - |q|^2)/2: removes the rounding drift of the
         * product to second order without a square root (ipe_quat_rotate). */
        const double n2 =
            s->q[0] * s->q[0] + s->q[1] * s->q[1] + s->q[2] * s->q[2] + s->q[3] * s->q[3];
        const double c = 1.5 - 0.5 * n2;
        for (int i = 0; i < 4; ++i) {
            s->q[i] *= c;
        }
    }
    ipe_mtv3(fr->R0, PV + 6, s->v);
    ipe_mtv3(fr->R0, PV + 9, s->w);
    if (Rs) {
        ipe_quat_to_matrix(s->q, Rs);
    }
}
