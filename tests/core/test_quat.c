/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * test_quat.c - quaternion algebra (ipe_quat.h, doc/model.md §1, Eq. 10-12): the Eq. 10 example,
 * orthogonality of R, R against an independently built z-x-z product of rotation matrices,
 * exp/log round trip, the kinematics against a finite difference, norm drift over 1e6 steps,
 * the quaternion of a rotation matrix and the map of an orientation by a rotation or a mirror.
 */
#include "ipe_linalg.h"
#include "ipe_quat.h"
#include "problems.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
/* cmocka after the standard headers it needs */
#include <cmocka.h>

#include "test_helpers.h"

/* Deterministic xorshift64* uniform numbers in [-1, 1). */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    return test_urand(&rng_state);
}

static void random_quat(double q[4])
{
    for (int i = 0; i < 4; ++i) {
        q[i] = urand();
    }
    assert_int_equal(ipe_quat_normalise(q), 0);
}

/* C = A B, 3x3 row-major. */
static void mm3(const double A[9], const double B[9], double C[9])
{
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
        }
    }
}

/* Eq. 10 example (doc/model.md §1): phi1 = -45 deg, phi2 = phi3 = 0 gives the long axis
 * (0.707, -0.707, 0) and cos(x1) = R_11 = +0.707. */
static void test_eq10_example(void **state)
{
    (void)state;
    double q[4], R[9], e1[3];
    ipe_quat_from_euler(-M_PI / 4, 0.0, 0.0, q);
    ipe_quat_to_matrix(q, R);
    ipe_quat_axis1(q, e1);
    const double h = sqrt(0.5);
    assert_true(fabs(e1[0] - h) < 1e-15 && fabs(e1[1] + h) < 1e-15 && fabs(e1[2]) < 1e-15);
    assert_true(fabs(R[0] - h) < 1e-15);
    for (int i = 0; i < 3; ++i) {
        assert_true(e1[i] == R[i]); /* axis1 is row 0 of R */
    }
}

/* Eq. 11 corrected: R(q) is orthogonal with det +1 for random q (the OCR's R_23 is not). */
static void test_eq11_orthogonal_det1(void **state)
{
    (void)state;
    for (int n = 0; n < 1000; ++n) {
        double q[4], R[9];
        random_quat(q);
        ipe_quat_to_matrix(q, R);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                const double d = ipe_dot3(R + 3 * i, R + 3 * j) - (i == j ? 1.0 : 0.0);
                assert_true(fabs(d) < 4e-15);
            }
        }
        double c[3];
        ipe_cross3(R, R + 3, c);
        assert_true(fabs(ipe_dot3(c, R + 6) - 1.0) < 4e-15);
    }
}

/* Eq. 10-11: R(q(phi)) equals (Rz(phi1) Rx(phi2) Rz(phi3))^T built from elementary active
 * rotation matrices, i.e. the z-x-z Euler convention with R mapping lab -> body. */
static void test_eq10_eq11_vs_zxz_product(void **state)
{
    (void)state;
    for (int n = 0; n < 200; ++n) {
        const double p1 = M_PI * urand(), p2 = M_PI * urand(), p3 = M_PI * urand();
        const double Z1[9] = {cos(p1), -sin(p1), 0, sin(p1), cos(p1), 0, 0, 0, 1};
        const double X2[9] = {1, 0, 0, 0, cos(p2), -sin(p2), 0, sin(p2), cos(p2)};
        const double Z3[9] = {cos(p3), -sin(p3), 0, sin(p3), cos(p3), 0, 0, 0, 1};
        double T[9], Rot[9], q[4], R[9];
        mm3(Z1, X2, T);
        mm3(T, Z3, Rot);
        ipe_quat_from_euler(p1, p2, p3, q);
        ipe_quat_to_matrix(q, R);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                assert_true(fabs(R[3 * i + j] - Rot[3 * j + i]) < 1e-15);
            }
        }
    }
}

/* Convention (ipe_conventions.h): q is the active rotation body -> lab, so
 * q (x) (0, a_b) (x) q* = (0, R^T a_b) and R maps lab to body. Also checks ipe_quat_mul. */
static void test_conv_R_vs_sandwich_product(void **state)
{
    (void)state;
    for (int n = 0; n < 200; ++n) {
        double q[4], R[9], ab[4] = {0.0, urand(), urand(), urand()}, t[4], r[4], a[3];
        random_quat(q);
        ipe_quat_to_matrix(q, R);
        const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
        ipe_quat_mul(q, ab, t);
        ipe_quat_mul(t, qc, r);
        ipe_mtv3(R, ab + 1, a);
        assert_true(fabs(r[0]) < 1e-15);
        for (int i = 0; i < 3; ++i) {
            assert_true(fabs(r[1 + i] - a[i]) < 1e-15);
        }
    }
    /* Non-unit q: the matrix is that of q/|q|. */
    double q[4] = {0.3, -0.4, 1.2, 0.7}, R1[9], R2[9];
    ipe_quat_to_matrix(q, R1);
    for (int i = 0; i < 4; ++i) {
        q[i] *= 3.7;
    }
    ipe_quat_to_matrix(q, R2);
    for (int i = 0; i < 9; ++i) {
        assert_true(fabs(R1[i] - R2[i]) < 1e-15);
    }
}

/* exp/log: log(exp(theta)) = theta for |theta| < pi, including tiny angles (series branch) and
 * angles near pi; exp(log(q)) = +-q. Rotation by (0, 0, pi/2) takes the long axis to e2. */
static void test_exp_log_roundtrip(void **state)
{
    (void)state;
    /* both sides of the series' range |theta| < 0.1 of ipe_quat_exp */
    const double scales[8] = {1e-12, 1e-6, 1e-3, 0.05, 0.0999, 0.1001, 1.0, 3.1};
    for (int k = 0; k < 8; ++k) {
        for (int n = 0; n < 200; ++n) {
            double th[3] = {urand(), urand(), urand()};
            const double s = scales[k] / sqrt(ipe_dot3(th, th));
            for (int i = 0; i < 3; ++i) {
                th[i] *= s;
            }
            double q[4], th2[3];
            ipe_quat_exp(th, q);
            assert_true(fabs(q[0] * q[0] + ipe_dot3(q + 1, q + 1) - 1.0) < 1e-15);
            /* independent: (cos(t/2), sin(t/2) n) */
            const double t = scales[k];
            assert_true(fabs(q[0] - cos(0.5 * t)) < 1e-15);
            for (int i = 0; i < 3; ++i) {
                assert_true(fabs(q[1 + i] - sin(0.5 * t) * th[i] / t) < 1e-15);
            }
            ipe_quat_log(q, th2);
            for (int i = 0; i < 3; ++i) {
                assert_true(fabs(th2[i] - th[i]) < 1e-15 * (1.0 + t) + 1e-16 * t);
            }
        }
    }
    for (int n = 0; n < 200; ++n) {
        double q[4], th[3], q2[4];
        random_quat(q);
        ipe_quat_log(q, th);
        assert_true(sqrt(ipe_dot3(th, th)) <= M_PI + 1e-15);
        ipe_quat_exp(th, q2);
        const double sg = q[0] * q2[0] < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < 4; ++i) {
            assert_true(fabs(sg * q2[i] - q[i]) < 1e-15);
        }
    }
    double q[4] = {1.0, 0.0, 0.0, 0.0}, e1[3];
    const double th[3] = {0.0, 0.0, 0.5 * M_PI};
    ipe_quat_rotate(q, th);
    ipe_quat_axis1(q, e1);
    assert_true(fabs(e1[0]) < 1e-15 && fabs(e1[1] - 1.0) < 1e-15 && fabs(e1[2]) < 1e-15);
}

/* Eq. 12: ipe_quat_rate against (a) the central difference of q(t) = exp(t w / 2) (x) q0,
 * the exact motion for constant lab w, and (b) Eq. 12 written out with w_b = R w. */
static void test_eq12_rate_vs_finite_difference(void **state)
{
    (void)state;
    for (int n = 0; n < 100; ++n) {
        double q[4], w[3] = {100.0 * urand(), 100.0 * urand(), 100.0 * urand()}, dq[4];
        random_quat(q);
        ipe_quat_rate(q, w, dq);
        const double h = 1e-6;
        double qp[4], qm[4], thp[3], thm[3];
        for (int i = 0; i < 3; ++i) {
            thp[i] = h * w[i];
            thm[i] = -h * w[i];
        }
        memcpy(qp, q, sizeof qp);
        memcpy(qm, q, sizeof qm);
        ipe_quat_rotate(qp, thp);
        ipe_quat_rotate(qm, thm);
        for (int i = 0; i < 4; ++i) {
            const double fd = (qp[i] - qm[i]) / (2.0 * h);
            assert_true(fabs(fd - dq[i]) < 3e-7); /* h^2/6 |w/2|^3 + rounding */
        }
        double R[9], wb[3];
        ipe_quat_to_matrix(q, R);
        ipe_mv3(R, w, wb);
        const double e12[4] = {0.5 * (-q[1] * wb[0] - q[2] * wb[1] - q[3] * wb[2]),
                               0.5 * (q[0] * wb[0] - q[3] * wb[1] + q[2] * wb[2]),
                               0.5 * (q[3] * wb[0] + q[0] * wb[1] - q[1] * wb[2]),
                               0.5 * (-q[2] * wb[0] + q[1] * wb[1] + q[0] * wb[2])};
        for (int i = 0; i < 4; ++i) {
            assert_true(fabs(e12[i] - dq[i]) < 1e-13);
        }
    }
}

/* House style / doc/model.md §1: |q| = 1 is kept by exact rotations: 1e6 random rotations (up to
 * pi per step) leave | |q| - 1 | < 1e-12. */
static void test_rotate_norm_drift_1e6(void **state)
{
    (void)state;
    double q[4] = {1.0, 0.0, 0.0, 0.0};
    double worst = 0.0;
    for (long n = 0; n < 1000000; ++n) {
        const double th[3] = {1.8 * urand(), 1.8 * urand(), 1.8 * urand()};
        ipe_quat_rotate(q, th);
        const double e = fabs(sqrt(q[0] * q[0] + ipe_dot3(q + 1, q + 1)) - 1.0);
        worst = e > worst ? e : worst;
    }
    assert_true(worst < 1e-12);
}

/* ipe_quat_normalise: unit result, failure (q unchanged) for zero or non-finite q. */
/* ipe_quat_angle against the angle t it is built with, b = a (x) exp(t n), from 1e-12 to pi:
 * the small angles are where acos(|a . b|) would lose digits. */
static void test_angle_between(void **state)
{
    (void)state;
    const double ts[6] = {1e-12, 1e-7, 1e-3, 0.5, 3.0, 3.14159};
    for (int k = 0; k < 6; ++k) {
        for (int n = 0; n < 50; ++n) {
            double th0[3] = {urand(), urand(), urand()}, th[3] = {urand(), urand(), urand()};
            const double s = ts[k] / sqrt(ipe_dot3(th, th));
            for (int i = 0; i < 3; ++i) {
                th[i] *= s;
            }
            double a[4], e[4], b[4];
            ipe_quat_exp(th0, a);
            ipe_quat_exp(th, e);
            ipe_quat_mul(a, e, b);
            const double t = ipe_quat_angle(a, b);
            assert_true(fabs(t - ts[k]) <= 1e-14 * ts[k] + 4e-16);
            assert_true(fabs(ipe_quat_angle(b, a) - t) <= 4e-16 + 1e-15 * t);
        }
    }
}

static void test_normalise(void **state)
{
    (void)state;
    double q[4] = {1.0, 2.0, -2.0, 4.0};
    assert_int_equal(ipe_quat_normalise(q), 0);
    assert_true(fabs(q[0] - 0.2) < 1e-16 && fabs(q[3] - 0.8) < 1e-16);
    double z[4] = {0.0, 0.0, 0.0, 0.0};
    assert_int_equal(ipe_quat_normalise(z), -1);
    assert_true(z[0] == 0.0);
    double nq[4] = {NAN, 0.0, 0.0, 1.0};
    assert_int_equal(ipe_quat_normalise(nq), -1);
    assert_true(nq[3] == 1.0);
}

/* Rot(q) y: body components y to lab (R(q)^T y). */
static void body_to_lab(const double q[4], const double y[3], double x[3])
{
    double R[9];
    ipe_quat_to_matrix(q, R);
    for (int i = 0; i < 3; ++i) {
        x[i] = R[i] * y[0] + R[3 + i] * y[1] + R[6 + i] * y[2];
    }
}

static void matvec3(const double A[9], const double y[3], double x[3])
{
    for (int i = 0; i < 3; ++i) {
        x[i] = A[3 * i] * y[0] + A[3 * i + 1] * y[1] + A[3 * i + 2] * y[2];
    }
}

/* ipe_quat_from_rotation inverts ipe_quat_to_matrix (A = R(q)^T) to rounding at random angles
 * and at the pivots' edges (identity, half turns about each axis and a diagonal), q0 >= 0;
 * a non-orthogonal matrix, a reflection and a NaN are refused with q untouched. */
static void test_from_rotation_roundtrip(void **state)
{
    (void)state;
    double qs[8][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {0, 1, 1, 1}};
    for (int k = 5; k < 8; ++k) {
        random_quat(qs[k]);
    }
    assert_int_equal(ipe_quat_normalise(qs[4]), 0);
    for (int n = 0; n < 2000; ++n) {
        double q[4], R[9], A[9], p[4];
        if (n < 8) {
            for (int i = 0; i < 4; ++i) {
                q[i] = qs[n][i];
            }
        } else {
            random_quat(q);
        }
        ipe_quat_to_matrix_unit(q, R);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                A[3 * i + j] = R[3 * j + i];
            }
        }
        assert_int_equal(ipe_quat_from_rotation(A, p), 0);
        assert_true(p[0] >= 0.0);
        assert_true(ipe_quat_angle(p, q) < 1e-14);
        double e = 0.0; /* the same quaternion up to sign, component by component */
        const double sgn = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0 ? -1 : 1;
        for (int i = 0; i < 4; ++i) {
            e = fmax(e, fabs(p[i] - sgn * q[i]));
        }
        assert_true(e < 4e-16 * 8);
    }
    double q[4] = {0.5, 0.5, 0.5, 0.5};
    const double skew[9] = {1, 1e-6, 0, 0, 1, 0, 0, 0, 1};
    const double mirror[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
    const double nan[9] = {NAN, 0, 0, 0, 1, 0, 0, 0, 1};
    assert_int_equal(ipe_quat_from_rotation(skew, q), -1);
    assert_int_equal(ipe_quat_from_rotation(mirror, q), -1);
    assert_int_equal(ipe_quat_from_rotation(nan, q), -1);
    assert_true(q[0] == 0.5 && q[3] == 0.5);
}

/* ipe_quat_transform. A rotation T: every body vector y maps as T Rot(q) y = Rot(q') y (the
 * 1/8 turn of a cyclic sector and random ones). A mirror T = I - 2 n n^T: q' is a rotation whose
 * long axis and inclusion centre are the mirror images of the old ones - together they fix a
 * spheroid with its inclusion - for an inclusion off the axis, on it, and without one; T not
 * orthogonal is refused. */
static void test_transform_rotation_and_mirror(void **state)
{
    (void)state;
    const double c = cos(M_PI / 4), s = sin(M_PI / 4);
    const double Tz[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    const double rbs[3][3] = {{0.3e-6, -0.2e-6, 0.1e-6}, {0.4e-6, 0, 0}, {0, 0, 0}};
    double worst = 0.0;
    for (int n = 0; n < 500; ++n) {
        double T[9], q[4], q2[4];
        if (n == 0) {
            for (int i = 0; i < 9; ++i) {
                T[i] = Tz[i];
            }
        } else {
            double qt[4], R[9];
            random_quat(qt);
            ipe_quat_to_matrix_unit(qt, R);
            for (int i = 0; i < 9; ++i) {
                T[i] = R[i]; /* R(qt) is a rotation too */
            }
        }
        random_quat(q);
        for (int i = 0; i < 4; ++i) {
            q2[i] = q[i];
        }
        assert_int_equal(ipe_quat_transform(T, rbs[0], q2), 0);
        for (int k = 0; k < 3; ++k) {
            double y[3] = {urand(), urand(), urand()}, x[3], Tx[3], x2[3];
            body_to_lab(q, y, x);
            matvec3(T, x, Tx);
            body_to_lab(q2, y, x2);
            for (int i = 0; i < 3; ++i) {
                worst = fmax(worst, fabs(x2[i] - Tx[i]));
            }
        }
    }
    assert_true(worst < 1e-14);

    worst = 0.0;
    for (int n = 0; n < 600; ++n) {
        const double *rb = rbs[n % 3];
        double nv[3] = {urand(), urand(), urand()};
        const double nn = sqrt(ipe_dot3(nv, nv));
        double T[9], q[4], q2[4];
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                T[3 * i + j] = (i == j ? 1.0 : 0.0) - 2.0 * nv[i] * nv[j] / (nn * nn);
            }
        }
        random_quat(q);
        for (int i = 0; i < 4; ++i) {
            q2[i] = q[i];
        }
        assert_int_equal(ipe_quat_transform(T, rb, q2), 0);
        assert_true(fabs(q2[0] * q2[0] + q2[1] * q2[1] + q2[2] * q2[2] + q2[3] * q2[3] - 1) <
                    1e-15);
        const double e1[3] = {1, 0, 0};
        const double *ys[2] = {e1, rb};
        for (int k = 0; k < 2; ++k) {
            double x[3], Tx[3], x2[3];
            body_to_lab(q, ys[k], x);
            matvec3(T, x, Tx);
            body_to_lab(q2, ys[k], x2);
            const double scale = sqrt(ipe_dot3(ys[k], ys[k]));
            for (int i = 0; i < 3; ++i) {
                worst = fmax(worst, fabs(x2[i] - Tx[i]) / (scale > 0 ? scale : 1.0));
            }
        }
    }
    assert_true(worst < 1e-14);

    double q[4] = {1, 0, 0, 0};
    const double bad[9] = {1, 0, 0, 0, 2, 0, 0, 0, 1};
    assert_int_equal(ipe_quat_transform(bad, rbs[0], q), -1);
    assert_true(q[0] == 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eq10_example),
        cmocka_unit_test(test_eq11_orthogonal_det1),
        cmocka_unit_test(test_eq10_eq11_vs_zxz_product),
        cmocka_unit_test(test_conv_R_vs_sandwich_product),
        cmocka_unit_test(test_exp_log_roundtrip),
        cmocka_unit_test(test_eq12_rate_vs_finite_difference),
        cmocka_unit_test(test_rotate_norm_drift_1e6),
        cmocka_unit_test(test_angle_between),
        cmocka_unit_test(test_normalise),
        cmocka_unit_test(test_from_rotation_roundtrip),
        cmocka_unit_test(test_transform_rotation_and_mirror),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
