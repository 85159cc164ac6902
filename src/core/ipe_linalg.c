/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_linalg.c - Cholesky factorisation and symmetric eigen-decomposition for the small
 * (n <= 6) SPD matrices of the particle model. Plain loops: the matrices are tiny and the
 * hot path only calls ipe_chol_solve.
 */
#include "ipe_linalg.h"

#include <math.h>
#include <string.h>

int ipe_chol(int n, const double *A, double *Lout)
{
    double L[36];
    memset(L, 0, sizeof L);
    for (int j = 0; j < n; ++j) {
        double d = A[j * n + j];
        for (int k = 0; k < j; ++k) {
            d -= L[j * n + k] * L[j * n + k];
        }
        if (!(d > 0.0)) {
            return -1; /* not positive definite (or NaN) */
        }
        L[j * n + j] = sqrt(d);
        for (int i = j + 1; i < n; ++i) {
            double s = A[i * n + j];
            for (int k = 0; k < j; ++k) {
                s -= L[i * n + k] * L[j * n + k];
            }
            L[i * n + j] = s / L[j * n + j];
        }
    }
    memcpy(Lout, L, (size_t)(n * n) * sizeof(double));
    return 0;
}

void ipe_chol_solve(int n, const double *L, double *b)
{
    for (int i = 0; i < n; ++i) /* L y = b */
    {
        double s = b[i];
        for (int k = 0; k < i; ++k) {
            s -= L[i * n + k] * b[k];
        }
        b[i] = s / L[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) /* L^T x = y */
    {
        double s = b[i];
        for (int k = i + 1; k < n; ++k) {
            s -= L[k * n + i] * b[k];
        }
        b[i] = s / L[i * n + i];
    }
}

int ipe_sym_eig(int n, const double *A, double *w, double *Q)
{
    /* Cyclic Jacobi (Golub & Van Loan, Alg. 8.5.3): quadratically convergent and accurate to
     * rounding for the small, well-conditioned matrices met here. */
    double a[36], v[36];
    memcpy(a, A, (size_t)(n * n) * sizeof(double));
    memset(v, 0, sizeof v);
    for (int i = 0; i < n; ++i) {
        v[i * n + i] = 1.0;
    }
    double scale = 0.0;
    for (int i = 0; i < n * n; ++i) {
        scale += a[i] * a[i];
    }
    if (!isfinite(scale)) {
        return -1;
    }
    int converged = scale == 0.0;
    for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
        double off = 0.0;
        for (int p = 0; p < n; ++p) {
            for (int q = p + 1; q < n; ++q) {
                off += a[p * n + q] * a[p * n + q];
            }
        }
        if (off <= 1e-32 * scale) {
            converged = 1;
            break;
        }
        for (int p = 0; p < n; ++p) {
            for (int q = p + 1; q < n; ++q) {
                const double apq = a[p * n + q];
                if (apq == 0.0) {
                    continue;
                }
                const double theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                const double t =
                    (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                const double c = 1.0 / sqrt(t * t + 1.0);
                const double s = t * c;
                for (int k = 0; k < n; ++k) /* a <- a J (columns p, q) */
                {
                    const double akp = a[k * n + p], akq = a[k * n + q];
                    a[k * n + p] = c * akp - s * akq;
                    a[k * n + q] = s * akp + c * akq;
                }
                for (int k = 0; k < n; ++k) /* a <- J^T a (rows p, q) */
                {
                    const double apk = a[p * n + k], aqk = a[q * n + k];
                    a[p * n + k] = c * apk - s * aqk;
                    a[q * n + k] = s * apk + c * aqk;
                }
                for (int k = 0; k < n; ++k) /* v <- v J */
                {
                    const double vkp = v[k * n + p], vkq = v[k * n + q];
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    if (!converged) {
        return -1;
    }
    for (int i = 0; i < n; ++i) {
        w[i] = a[i * n + i];
    }
    memcpy(Q, v, (size_t)(n * n) * sizeof(double));
    return 0;
}
