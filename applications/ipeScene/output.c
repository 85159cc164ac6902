/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * output.c - what ipeScene writes: the CSV time series (every number finite, all digits),
 * the summary of a run, the rows of a sweep, and files written as FILE.partial that are
 * renamed when complete (or kept as such after a failed run).
 */
#include "output.h"

#include "numbers.h"

#include "ipe_quat.h"
#include "ipe_scales.h"
#include "ipe_status.h"

#include <math.h>
#include <string.h>

const char ts_header[] = "t,t_hat,x1,x2,x3,q0,q1,q2,q3,v1,v2,v3,w1,w2,w3,e1_1,e1_2,e1_3,"
                         "angle_g_deg,cos_x1,wall_gap,event";

/* ------------------------------------------------------------------------------------ */
/* Output                                                                                  */

static int all_finite(const double *v, int n)
{
    for (int i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* t_hat = t / t_ref as CSV text: empty when undefined (v_t = 0) */
static const char *t_hat_text(char buf[32], double t, double t_ref)
{
    if (t_ref > 0.0)
        snprintf(buf, 32, "%.17g", t / t_ref);
    else
        buf[0] = '\0';
    return buf;
}

int write_row(void *user, const ipe_record *r)
{
    ts_writer *w = (ts_writer *)user;
    const ipe_state *s = &r->s;
    char th[32], tb[32];
    const double gap = isfinite(r->wall_gap) ? r->wall_gap : 0.0; /* +inf: no wall */
    const double v[] = {r->t,       w->t_ref > 0.0 ? r->t / w->t_ref : 0.0,
                        s->x[0],    s->x[1],
                        s->x[2],    s->q[0],
                        s->q[1],    s->q[2],
                        s->q[3],    s->v[0],
                        s->v[1],    s->v[2],
                        s->w[0],    s->w[1],
                        s->w[2],    r->e1[0],
                        r->e1[1],   r->e1[2],
                        r->angle_g, gap};
    if (!w->fp)
        return 0;
    if (!all_finite(v, (int)(sizeof v / sizeof v[0]))) {
        w->err = WR_NONFINITE; /* stops the run: never inf or nan in a file */
        w->t_bad = r->t;
        return 1;
    }
    /* all digits: a row at a requested time shows that time, and runs compare to 1e-16 */
    if (fprintf(w->fp,
                "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                fmt_num(tb, r->t), t_hat_text(th, r->t, w->t_ref), s->x[0], s->x[1], s->x[2],
                s->q[0], s->q[1], s->q[2], s->q[3], s->v[0], s->v[1], s->v[2], s->w[0], s->w[1],
                s->w[2], r->e1[0], r->e1[1], r->e1[2], r->angle_g / DEG, r->e1[0], gap,
                r->event) < 0) {
        w->err = WR_IO;
        return 1;
    }
    return 0;
}

FILE *open_partial(const char *name, char *tmp, size_t tmplen)
{
    FILE *fp;
    snprintf(tmp, tmplen, "%s.partial", name);
    fp = fopen(tmp, "w");
    if (!fp)
        fprintf(stderr, "ipeScene: cannot write '%s'\n", tmp);
    return fp;
}

/* ok: rename to the final name; not ok: remove, or keep as FILE.partial if keep and it was
 * written completely (a write error, e.g. a full disk, removes it: say so, and never claim
 * that it is kept) */
int close_partial(FILE *fp, const char *tmp, const char *name, int ok, int keep)
{
    int bad = ferror(fp);
    if (fclose(fp) != 0)
        bad = 1;
    if (!ok && keep && !bad)
        return 1;
    if (!ok || bad) {
        remove(tmp);
        if (bad)
            fprintf(stderr, "ipeScene: error writing '%s' (disk full?); '%s' is removed\n", name,
                    tmp);
        return -1;
    }
    if (rename(tmp, name) != 0) {
        fprintf(stderr, "ipeScene: cannot rename '%s' to '%s'\n", tmp, name);
        remove(tmp);
        return -1;
    }
    return 0;
}

static const char *stop_name(ipe_stop s)
{
    switch (s) {
        case IPE_STOP_END:
            return "end";
        case IPE_STOP_WALL:
            return "wall";
        case IPE_STOP_ALIGN:
            return "aligned";
        case IPE_STOP_FLIPS:
            return "flips";
        case IPE_STOP_CALLBACK:
            return "callback";
        default:
            return "error";
    }
}

/* Every number the summary and a sweep row derive from a run is finite (x_hat = x/d_eq or
 * t_hat can overflow where x and t do not). */
int results_finite(const run_setup *r, const ipe_run_result *res)
{
    const double th = r->t_ref > 0.0 ? r->t_ref : 1.0, d = r->b.d_eq;
    const double v[] = {res->t / th,        res->t_align / th,  res->t_rot,
                        res->s.x[0] / d,    res->s.x[1] / d,    res->s.x[2] / d,
                        res->x_wall[0] / d, res->x_wall[1] / d, res->x_wall[2] / d,
                        res->s.v[0],        res->s.v[1],        res->s.v[2],
                        res->s.w[0],        res->s.w[1],        res->s.w[2],
                        res->t_wall,        res->angle_g_min,   r->v_t};
    const int nf = res->n_flips < IPE_SCENE_MAX_FLIPS ? res->n_flips : IPE_SCENE_MAX_FLIPS;
    return all_finite(v, (int)(sizeof v / sizeof v[0])) && all_finite(res->t_flip, nf) &&
           all_finite(res->s.q, 4);
}

void print_summary(FILE *fp, const cfg *c, const run_setup *r, const ipe_run_result *res,
                   int status, double cpu)
{
    int i;
    double e1[3];
    ipe_scales scl;
    ipe_fluid f;
    int have_scales;
    ipe_quat_axis1(res->s.q, e1);
    ipe_scene_sample(&r->sc, r->s0.x, 0.0, &f);
    have_scales = f.mu > 0.0 && ipe_scales_compute(&r->b, &f, &scl) == IPE_SUCCESS;
    fprintf(fp, "# ipeScene summary\n");
    fprintf(fp, "scene = %s\n", ipe_scene_kind_name(r->sc.kind));
    fprintf(fp, "model = %s\nintegrator = %s\n", ipe_model_name(r->ctl.model), r->ctl.step->name);
    fprintf(fp, "lambda = %.6g\nd_eq = %.6e m\na = %.6e, %.6e, %.6e m\n", r->b.lambda, r->b.d_eq,
            r->b.a[0], r->b.a[1], r->b.a[2]);
    fprintf(fp, "m = %.6e kg\nrho_p = %.6g kg/m^3\nrC_b = %.6e, %.6e, %.6e m\n", r->b.m, r->b.rho_p,
            r->b.rC_b[0], r->b.rC_b[1], r->b.rC_b[2]);
    fprintf(fp, "dm_s/m_e = %.6g\nrho_s/rho_e = %.6g\n", r->b.m_e > 0 ? r->b.dm_s / r->b.m_e : 0,
            r->b.rho_e > 0 ? r->b.rho_s / r->b.rho_e : 0);
    if (r->protrudes)
        fprintf(fp, "warning = the inclusion sphere pokes out of the ellipsoid surface\n");
    fprintf(fp, "v_t = %.6e m/s   # Eq. 14, homogeneous particle\n", r->v_t);
    if (r->t_ref > 0.0)
        fprintf(fp, "t_ref = d_eq/|v_t| = %.6e s\n", r->t_ref);
    else
        fprintf(fp, "t_ref = -   # v_t = 0: no t_hat\n");
    if (have_scales)
        fprintf(fp, "tau_min = %.6e s\ntau_max = %.6e s\ntau_p = %.6e s\n", scl.tau_min,
                scl.tau_max, scl.tau_p);
    fprintf(fp, "status = %s\nstop = %s\n", ipe_status_name(status), stop_name(res->stop));
    fprintf(fp, "t_final = %.10e s\n", res->t);
    if (r->t_ref > 0.0)
        fprintf(fp, "t_hat_final = %.6f\n", res->t / r->t_ref);
    fprintf(fp, "x_final = %.10e, %.10e, %.10e m\n", res->s.x[0], res->s.x[1], res->s.x[2]);
    fprintf(fp, "x_hat_final = %.4f, %.4f, %.4f\n", res->s.x[0] / r->b.d_eq,
            res->s.x[1] / r->b.d_eq, res->s.x[2] / r->b.d_eq);
    fprintf(fp, "q_final = %.10f, %.10f, %.10f, %.10f\n", res->s.q[0], res->s.q[1], res->s.q[2],
            res->s.q[3]);
    fprintf(fp, "v_final = %.8e, %.8e, %.8e m/s\n", res->s.v[0], res->s.v[1], res->s.v[2]);
    fprintf(fp, "w_final = %.8e, %.8e, %.8e rad/s\n", res->s.w[0], res->s.w[1], res->s.w[2]);
    fprintf(fp, "e1_final = %.8f, %.8f, %.8f\ncos_x1_final = %.8f\n", e1[0], e1[1], e1[2], e1[0]);
    fprintf(fp, "angle_g_final = %.6f deg\nangle_g_min = %.6f deg\n",
            ipe_scene_angle_to_gravity(&r->b, res->s.q, r->sc.g) / DEG, res->angle_g_min / DEG);
    fprintf(fp, "n_flips = %d\nt_flip =", res->n_flips);
    for (i = 0; i < res->n_flips && i < IPE_SCENE_MAX_FLIPS; ++i)
        fprintf(fp, "%s %.10e", i ? "," : "", res->t_flip[i]);
    fprintf(fp, " s\nt_rot = %.10e s   # full rotation: flips k..k+2\n", res->t_rot);
    if (c->kind == IPE_SCENE_LINEAR && c->from[P_GRAD] == FROM_DEFAULT)
        fprintf(fp, "t_rot_gd = %.6f   # t_rot |gd|\n", res->t_rot * fabs(c->gd));
    fprintf(fp, "aligned = %d\nt_align = %.10e s\n", res->aligned, res->t_align);
    if (r->t_ref > 0.0)
        fprintf(fp, "t_hat_align = %.4f\n", res->t_align / r->t_ref);
    fprintf(fp, "wall = %d\nt_wall = %.10e s\nx_wall = %.10e, %.10e, %.10e m\n", res->wall,
            res->t_wall, res->x_wall[0], res->x_wall[1], res->x_wall[2]);
    fprintf(fp, "x_hat_wall = %.4f, %.4f, %.4f\n", res->x_wall[0] / r->b.d_eq,
            res->x_wall[1] / r->b.d_eq, res->x_wall[2] / r->b.d_eq);
    fprintf(fp, "steps = %ld\nrejects = %ld\nrhs = %ld\nsteps_locate = %ld\nrhs_locate = %ld\n",
            res->cnt.steps, res->cnt.rejects, res->cnt.rhs, res->cnt_locate.steps,
            res->cnt_locate.rhs);
    /* the drag is Stokes drag: Re_p << 1 (doc/model.md §3) */
    fprintf(fp, "re_p_max = %.6g   # max over sub-steps of rho |u - v| d_eq / mu\n",
            res->cnt.re_max);
    fprintf(fp, "cpu = %.4f s\n", cpu);
}

const char sweep_header[] =
    "status,stop,t_final,t_hat_final,x1,x2,x3,x_hat1,x_hat2,cos_x1,angle_g_deg,n_flips,t_flip1,"
    "t_rot,t_rot_gd,aligned,t_align,t_hat_align,wall,t_wall,x_wall1,x_wall2,x_wall3,"
    "x_hat_wall1,steps,rhs,m,rC1,protrudes";

void sweep_row(FILE *fp, const cfg *c, const run_setup *r, const ipe_run_result *res, int status)
{
    double e1[3];
    char th[32], ta[32];
    ipe_quat_axis1(res->s.q, e1);
    if (r->t_ref > 0.0) {
        snprintf(th, sizeof th, "%.6f", res->t / r->t_ref);
        snprintf(ta, sizeof ta, "%.4f", res->t_align / r->t_ref);
    } else
        th[0] = ta[0] = '\0'; /* no t_hat without settling */
    fprintf(fp,
            "%s,%s,%.10e,%s,%.10e,%.10e,%.10e,%.6f,%.6f,%.8f,%.6f,%d,%.10e,%.10e,%.6f,%d,"
            "%.10e,%s,%d,%.10e,%.10e,%.10e,%.10e,%.6f,%ld,%ld,%.6e,%.6e,%d\n",
            ipe_status_name(status), stop_name(res->stop), res->t, th, res->s.x[0], res->s.x[1],
            res->s.x[2], res->s.x[0] / r->b.d_eq, res->s.x[1] / r->b.d_eq, e1[0],
            ipe_scene_angle_to_gravity(&r->b, res->s.q, r->sc.g) / DEG, res->n_flips,
            res->n_flips > 0 ? res->t_flip[0] : 0.0, res->t_rot,
            c->kind == IPE_SCENE_LINEAR ? res->t_rot * fabs(c->gd) : 0.0, res->aligned,
            res->t_align, ta, res->wall, res->t_wall, res->x_wall[0], res->x_wall[1],
            res->x_wall[2], res->x_wall[0] / r->b.d_eq, res->cnt.steps, res->cnt.rhs, r->b.m,
            r->b.rC_b[0], r->protrudes);
}
