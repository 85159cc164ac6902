/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * test_scales.c - the particle Reynolds number (ipe_scales_reynolds), its record by
 * ipe_evolve_step and its fixed log-spaced histogram (ipe_scales.h).
 */
#include "ipe_body.h"
#include "ipe_evolve.h"
#include "ipe_quat.h"
#include "ipe_scales.h"
#include "ipe_status.h"
#include "problems.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "test_helpers.h"

/* Re_p against |u - v| d_eq rho / mu computed here from the user's d_eq and the flow's
 * gradient written out by hand: a 3-D linear flow sampled away from the particle, so that
 * the fluid velocity at x_G is the sample's linear extension. */
static void test_reynolds_against_definition(void **state)
{
    (void)state;
    const double d_eq = 10e-6, lambda = 10.0;
    ipe_params p;
    memset(&p, 0, sizeof p);
    p.lambda = lambda;
    p.d_eq = d_eq;
    p.rho_e = 1000.0;
    const ipe_body b = make_body(p);
    ipe_fluid f = problem_still_air();
    const double x0[3] = {1e-3, -2e-3, 5e-4}, u0[3] = {2.0, -0.5, 0.25};
    const double L[9] = {10.0, 300.0, -20.0, -40.0, -10.0, 5.0, 7.0, 0.0, 0.0};
    memcpy(f.x0, x0, sizeof x0);
    memcpy(f.u, u0, sizeof u0);
    memcpy(f.L, L, sizeof L);
    ipe_state s = problem_generic_state(); /* x_G = (1e-5, -2e-5, 3e-6) */
    /* u(x_G) by hand: u0 + L (x_G - x0) */
    const double dx[3] = {1e-5 - 1e-3, -2e-5 + 2e-3, 3e-6 - 5e-4};
    const double ux = 2.0 + 10.0 * dx[0] + 300.0 * dx[1] - 20.0 * dx[2];
    const double uy = -0.5 - 40.0 * dx[0] - 10.0 * dx[1] + 5.0 * dx[2];
    const double uz = 0.25 + 7.0 * dx[0];
    const double slip =
        sqrt((ux - 1e-3) * (ux - 1e-3) + (uy + 4e-4) * (uy + 4e-4) + (uz - 2e-4) * (uz - 2e-4));
    const double expect = slip * d_eq * AIR_RHO / AIR_MU;
    const double re = ipe_scales_reynolds(&b, &f, &s);
    print_message("Re_p = %.15g, |u - v| d_eq rho / mu = %.15g (|u - v| = %.6g m/s)\n", re, expect,
                  slip);
    assert_true(fabs(re - expect) <= 1e-13 * expect);
    assert_true(expect > 1.0); /* the slip chosen makes it a finite-Re_p case: 1.78 */

    /* Galilean: the same slip anywhere gives the same Re_p; no slip gives 0; vacuum 0 */
    s.v[0] = ux, s.v[1] = uy, s.v[2] = uz;
    assert_true(ipe_scales_reynolds(&b, &f, &s) <= 1e-12);
    const ipe_fluid v = problem_vacuum();
    assert_true(ipe_scales_reynolds(&b, &v, &s) == 0.0);
}

/* ipe_evolve_step records Re_p of the start state of each accepted sub-step and the running
 * maximum: a particle released at rest in a uniform stream of 1 m/s relaxes towards it, so the
 * first sub-step's Re_p is the largest, |u| d_eq rho / mu, and later ones fall. */
static void test_evolve_records_reynolds(void **state)
{
    (void)state;
    const ipe_body b = make_body(problem_settling_params(1.25));
    ipe_fluid f = problem_still_air();
    f.u[0] = 1.0;
    ipe_control c;
    ipe_control_default(&c, &b);
    ipe_state s;
    memset(&s, 0, sizeof s);
    ipe_quat_from_euler(-M_PI / 4, 0.0, 0.0, s.q);
    const double re0 = 1.0 * 1e-6 * AIR_RHO / AIR_MU; /* d_eq 1 um at rest */
    ipe_counters cnt = {0};
    double h = 0.0, taken = 0.0;
    assert_int_equal(ipe_evolve_step(&c, &b, &f, 1e-3, &h, &taken, &s, &cnt), IPE_SUCCESS);
    assert_true(fabs(cnt.re - re0) <= 1e-14 * re0);
    assert_true(cnt.re_max == cnt.re);
    const ipe_state s1 = s;
    assert_int_equal(ipe_evolve_step(&c, &b, &f, 1e-3, &h, &taken, &s, &cnt), IPE_SUCCESS);
    const double slip =
        sqrt((1.0 - s1.v[0]) * (1.0 - s1.v[0]) + s1.v[1] * s1.v[1] + s1.v[2] * s1.v[2]);
    assert_true(fabs(cnt.re - slip * 1e-6 * AIR_RHO / AIR_MU) <= 1e-13 * re0);
    assert_true(cnt.re < re0);
    assert_true(cnt.re_max == re0 || fabs(cnt.re_max - re0) <= 1e-14 * re0);
    assert_int_equal(cnt.steps, 2);
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The histogram's bins and quantile against a sorted sample: the quantile is an upper bound
 * within one bin (factor 10^(1/16)) of the exact order statistic; a sample's maximum and the
 * bin of 1 are exact. */
static void test_reynolds_histogram(void **state)
{
    (void)state;
    assert_int_equal(ipe_scales_reynolds_bin(0.0), 0);
    assert_int_equal(ipe_scales_reynolds_bin(0.99e-6), 0);
    assert_int_equal(ipe_scales_reynolds_bin(1e-6), 1);
    assert_int_equal(ipe_scales_reynolds_bin(1.0), 1 + 6 * IPE_RE_PER_DECADE);
    assert_int_equal(ipe_scales_reynolds_bin(0.999999), 6 * IPE_RE_PER_DECADE);
    assert_int_equal(ipe_scales_reynolds_bin(1e7), IPE_RE_BINS - 1);
    assert_int_equal(ipe_scales_reynolds_bin(NAN), IPE_RE_BINS - 1);
    assert_true(fabs(ipe_scales_reynolds_bin_upper(6 * IPE_RE_PER_DECADE) - 1.0) < 1e-15);
    assert_true(isinf(ipe_scales_reynolds_bin_upper(IPE_RE_BINS - 1)));
    for (int k = 1; k < IPE_RE_BINS - 1; ++k) { /* every bin holds its lower edge */
        const double lo = ipe_scales_reynolds_bin_upper(k - 1);
        assert_int_equal(ipe_scales_reynolds_bin(lo * (1.0 + 1e-12)), k);
    }

    enum { N = 10007 };
    static double re[N];
    long hist[IPE_RE_BINS] = {0};
    uint64_t rng = 42;
    double re_max = 0.0;
    for (int i = 0; i < N; ++i) {
        re[i] = pow(10.0, 3.0 * test_urand(&rng) - 1.0); /* log-uniform 1e-4 .. 1e2 */
        ++hist[ipe_scales_reynolds_bin(re[i])];
        re_max = re[i] > re_max ? re[i] : re_max;
    }
    qsort(re, N, sizeof re[0], cmp_double);
    const double ps[] = {0.5, 0.9, 0.99, 1.0};
    for (size_t i = 0; i < sizeof ps / sizeof ps[0]; ++i) {
        const double exact = re[(long)ceil(ps[i] * N) - 1],
                     q = ipe_scales_reynolds_quantile(hist, re_max, ps[i]);
        print_message("p = %.2f: exact %.6g, histogram %.6g (ratio %.4f)\n", ps[i], exact, q,
                      q / exact);
        assert_true(q >= exact);
        assert_true(q <= exact * pow(10.0, 1.0 / IPE_RE_PER_DECADE) * (1.0 + 1e-12));
    }
    assert_true(ipe_scales_reynolds_quantile(hist, re_max, 1.0) == re_max);
    const long none[IPE_RE_BINS] = {0};
    assert_true(ipe_scales_reynolds_quantile(none, 0.0, 0.99) == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reynolds_against_definition),
        cmocka_unit_test(test_evolve_records_reynolds),
        cmocka_unit_test(test_reynolds_histogram),
    };
    return cmocka_run_group_tests_name("scales", tests, NULL, NULL);
}
