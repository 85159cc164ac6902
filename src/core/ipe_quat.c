/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_quat.c - unit quaternions for the particle orientation (doc/model.md §1, Eq. 10-12).
 * Convention (ipe_conventions.h): scalar first, q is the active rotation body -> lab, and
 * R(q) = Rot(q)^T maps lab to body components.
 */
#include "ipe_quat.h"

#include <math.h>

void ipe_quat_from_euler(double phi1, double phi2, double phi3, double q[4])
{
    /* Eq. 10: q = qz(phi1) (x) qx(phi2) (x) qz(phi3), i.e. Rot = Rz(phi1) Rx(phi2) Rz(phi3). */
    const double cp = cos(0.5 * (phi1 + phi3)), sp = sin(0.5 * (phi1 + phi3));
    const double cm = cos(0.5 * (phi1 - phi3)), sm = sin(0.5 * (phi1 - phi3));
    const double c2 = cos(0.5 * phi2), s2 = sin(0.5 * phi2);
    q[0] = cp * c2;
    q[1] = cm * s2;
    q[2] = sm * s2;
    q[3] = sp * c2;
}

/* The matrix of Eq. 11 (corrected, doc/model.md §1) with the factor s = 2/|q|^2 given. */
static void matrix_scaled(const double q[4], double s, double R[9])
{
    const double q11 = s * q[1] * q[1], q22 = s * q[2] * q[2], q33 = s * q[3] * q[3];
    const double q01 = s * q[0] * q[1], q02 = s * q[0] * q[2], q03 = s * q[0] * q[3];
    const double q12 = s * q[1] * q[2], q13 = s * q[1] * q[3], q23 = s * q[2] * q[3];
    R[0] = 1.0 - q22 - q33;
    R[1] = q12 + q03;
    R[2] = q13 - q02;
    R[3] = q12 - q03;
    R[4] = 1.0 - q11 - q33;
    R[5] = q23 + q01;
    R[6] = q13 + q02;
    R[7] = q23 - q01;
    R[8] = 1.0 - q11 - q22;
}

void ipe_quat_to_matrix(const double q[4], double R[9])
{
    /* The homogeneous form: with s = 2/|q|^2 the matrix is that of q/|q| without a square root,
     * so slightly non-unit stage quaternions are safe. */
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    matrix_scaled(q, 2.0 / n2, R);
}

void ipe_quat_to_matrix_unit(const double q[4], double R[9])
{
    matrix_scaled(q, 2.0, R);
}

void ipe_quat_axis1(const double q[4], double e1[3])
{
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    const double s = 2.0 / n2;
    e1[0] = 1.0 - s * (q[2] * q[2] + q[3] * q[3]);
    e1[1] = s * (q[1] * q[2] + q[0] * q[3]);
    e1[2] = s * (q[1] * q[3] - q[0] * q[2]);
}

void ipe_quat_mul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

void ipe_quat_exp(const double theta[3], double q[4])
{
    const double t2 = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
    double c, sinc; /* cos(t/2) and sin(t/2)/t */
    if (t2 < 1e-8) {
        /* u <= 2.5e-9: the u^2 terms are below 3e-19 (a sub-step of a settling particle
         * turns 1e-5 rad or less) */
        const double u = 0.25 * t2;
        c = 1.0 - 0.5 * u;
        sinc = 0.5 * (1.0 - u * (1.0 / 6));
    } else if (t2 < 1e-2) {
        /* Series in u = (t/2)^2 <= 0.0025 to u^4 (the next terms are below 3e-20): a
         * sub-step turns far less than 0.1 rad, so sin and cos are rarely needed. */
        const double u = 0.25 * t2;
        c = 1.0 -
            0.5 * u * (1.0 - u * (1.0 / 12) * (1.0 - u * (1.0 / 30) * (1.0 - u * (1.0 / 56))));
        sinc = 0.5 *
               (1.0 - u * (1.0 / 6) *
                          (1.0 - u * (1.0 / 20) * (1.0 - u * (1.0 / 42) * (1.0 - u * (1.0 / 72)))));
    } else {
        const double t = sqrt(t2);
        c = cos(0.5 * t);
        sinc = sin(0.5 * t) / t;
    }
    q[0] = c;
    q[1] = sinc * theta[0];
    q[2] = sinc * theta[1];
    q[3] = sinc * theta[2];
}

void ipe_quat_rotate(double q[4], const double theta[3])
{
    double e[4], r[4];
    ipe_quat_exp(theta, e);
    ipe_quat_mul(e, q, r);
    /* One Newton step towards |q| = 1, q (3 - |q|^2)/2: removes the rounding drift of the
     * product to second order without a square root, so |q| = 1 holds over any number of
     * steps (a plain product would random-walk away). */
    const double n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    const double c = 1.5 - 0.5 * n2;
    for (int i = 0; i < 4; ++i) {
        q[i] = c * r[i];
    }
}

void ipe_quat_rate(const double q[4], const double w[3], double dqdt[4])
{
    /* Eq. 12, 1/2 q (x) (0, w_b) with w_b = R w, equals 1/2 (0, w) (x) q: no R needed. */
    dqdt[0] = -0.5 * (w[0] * q[1] + w[1] * q[2] + w[2] * q[3]);
    dqdt[1] = 0.5 * (w[0] * q[0] + w[1] * q[3] - w[2] * q[2]);
    dqdt[2] = 0.5 * (w[1] * q[0] + w[2] * q[1] - w[0] * q[3]);
    dqdt[3] = 0.5 * (w[2] * q[0] + w[0] * q[2] - w[1] * q[1]);
}

int ipe_quat_normalise(double q[4])
{
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (!(n2 > 0.0) || !isfinite(n2)) {
        return -1;
    }
    const double s = 1.0 / sqrt(n2);
    for (int i = 0; i < 4; ++i) {
        q[i] *= s;
    }
    return 0;
}

void ipe_quat_log(const double q[4], double theta[3])
{
    /* q and -q are the same rotation: take q0 >= 0 so that the angle is in [0, pi]. */
    const double sgn = q[0] < 0.0 ? -1.0 : 1.0;
    const double n = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double c = fabs(q[0]);
    /* angle/n = 2 atan2(n, c)/n has no cancellation; its n -> 0 limit is 2/c. */
    const double f = n > 0.0 ? 2.0 * atan2(n, c) / n : (c > 0.0 ? 2.0 / c : 0.0);
    theta[0] = sgn * f * q[1];
    theta[1] = sgn * f * q[2];
    theta[2] = sgn * f * q[3];
}

double ipe_quat_angle(const double a[4], const double b[4])
{
    const double bc[4] = {b[0], -b[1], -b[2], -b[3]};
    double d[4];
    ipe_quat_mul(a, bc, d);
    return 2.0 * atan2(sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]), fabs(d[0]));
}

/* |A^T A - I|_max and det A of a row-major 3x3 matrix; -1 if A is not finite. */
static double orthogonality_defect(const double A[9], double *det)
{
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            const double aij = A[i] * A[j] + A[3 + i] * A[3 + j] + A[6 + i] * A[6 + j];
            const double e = fabs(aij - (i == j ? 1.0 : 0.0));
            worst = e > worst ? e : worst;
        }
    }
    *det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
           A[2] * (A[3] * A[7] - A[4] * A[6]);
    return isfinite(worst) && isfinite(*det) ? worst : -1.0;
}

int ipe_quat_from_rotation(const double A[9], double q[4])
{
    double det;
    const double defect = orthogonality_defect(A, &det);
    if (defect < 0.0 || defect > 1e-9 || fabs(det - 1.0) > 1e-9) {
        return -1;
    }
    /* Shepperd (1978): divide by the largest of 4 q0^2, 4 q1^2, 4 q2^2, 4 q3^2 (never below 1). */
    const double tr = A[0] + A[4] + A[8];
    double r[4];
    if (tr >= A[0] && tr >= A[4] && tr >= A[8]) {
        const double s = 2.0 * sqrt(1.0 + tr); /* 4 q0 */
        r[0] = 0.25 * s;
        r[1] = (A[7] - A[5]) / s;
        r[2] = (A[2] - A[6]) / s;
        r[3] = (A[3] - A[1]) / s;
    } else if (A[0] >= A[4] && A[0] >= A[8]) {
        const double s = 2.0 * sqrt(1.0 + A[0] - A[4] - A[8]); /* 4 q1 */
        r[0] = (A[7] - A[5]) / s;
        r[1] = 0.25 * s;
        r[2] = (A[1] + A[3]) / s;
        r[3] = (A[2] + A[6]) / s;
    } else if (A[4] >= A[8]) {
        const double s = 2.0 * sqrt(1.0 - A[0] + A[4] - A[8]); /* 4 q2 */
        r[0] = (A[2] - A[6]) / s;
        r[1] = (A[1] + A[3]) / s;
        r[2] = 0.25 * s;
        r[3] = (A[5] + A[7]) / s;
    } else {
        const double s = 2.0 * sqrt(1.0 - A[0] - A[4] + A[8]); /* 4 q3 */
        r[0] = (A[3] - A[1]) / s;
        r[1] = (A[2] + A[6]) / s;
        r[2] = (A[5] + A[7]) / s;
        r[3] = 0.25 * s;
    }
    const double sgn = r[0] < 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) {
        q[i] = sgn * r[i];
    }
    return ipe_quat_normalise(q);
}

int ipe_quat_transform(const double T[9], const double r_b[3], double q[4])
{
    double det;
    const double defect = orthogonality_defect(T, &det);
    if (defect < 0.0 || defect > 1e-9) {
        return -1;
    }
    double P[9];
    for (int i = 0; i < 9; ++i) {
        P[i] = T[i];
    }
    if (det < 0.0) {
        /* The body's mirror plane: normal e1 x r_b in body axes, (0, -r3, r2)/|.|, or axis 3
         * when the inclusion is on the axis (or there is none). */
        double m_b[3] = {0.0, -r_b[2], r_b[1]};
        const double n = sqrt(m_b[1] * m_b[1] + m_b[2] * m_b[2]);
        if (n > 0.0) {
            m_b[1] /= n;
            m_b[2] /= n;
        } else {
            m_b[2] = 1.0;
        }
        /* Lab components m = R^T m_b (R maps lab to body). */
        double R[9], m[3];
        ipe_quat_to_matrix(q, R);
        for (int i = 0; i < 3; ++i) {
            m[i] = R[i] * m_b[0] + R[3 + i] * m_b[1] + R[6 + i] * m_b[2];
        }
        /* P = T (I - 2 m m^T) */
        for (int i = 0; i < 3; ++i) {
            const double Tm = T[3 * i] * m[0] + T[3 * i + 1] * m[1] + T[3 * i + 2] * m[2];
            for (int j = 0; j < 3; ++j) {
                P[3 * i + j] = T[3 * i + j] - 2.0 * Tm * m[j];
            }
        }
    }
    double qP[4], r[4];
    if (ipe_quat_from_rotation(P, qP) != 0) {
        return -1;
    }
    ipe_quat_mul(qP, q, r);
    if (ipe_quat_normalise(r) != 0) {
        return -1;
    }
    for (int i = 0; i < 4; ++i) {
        q[i] = r[i];
    }
    return 0;
}
