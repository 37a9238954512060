/* BVH export: hierarchy from the model, motion resampled from a trajectory, y-up, degrees. */
#include "tentou/bvh.h"
#include "engine/spatial.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define RAD2DEG (180.0 / TNI_PI)
#define MAX_FRAMES 10000000L /* a guard against a typo in the frame rate */

/* ---- axes ---- */

/* BVH axis i is tentou axis perm[i]: X = y, Y = z, Z = x. */
static const int perm[3] = {1, 2, 0};

void tn_bvh_from_world(const double v[3], double out[3])
{
    double t[3];
    t[0] = v[perm[0]]; t[1] = v[perm[1]]; t[2] = v[perm[2]];
    out[0] = t[0]; out[1] = t[1]; out[2] = t[2];
}

/* R' = C R C^T for the permutation C above: the same rotation written in BVH axes. */
static void rot_to_bvh(const double R[9], double out[9])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            out[3 * i + j] = R[3 * perm[i] + perm[j]];
}

/* ---- rotations ---- */

/* x shifted by a multiple of 2 pi to lie within pi of ref. */
static double unwrap(double x, double ref)
{
    return x + 2.0 * TNI_PI * floor((ref - x) / (2.0 * TNI_PI) + 0.5);
}

static double dist2(const double a[3], const double b[3])
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
           (a[2] - b[2]) * (a[2] - b[2]);
}

/* Euler angles (a, b, c) of R = Rz(a) Rx(b) Ry(c), radians, the solution nearest ref.
 * With s = sin, k = cos: R[7] = sb, R[1] = -sa kb, R[4] = ca kb, R[6] = -kb sc, R[8] = kb kc. */
static void euler_zxy(const double R[9], const double ref[3], double out[3])
{
    double sb = R[7], kb = hypot(R[1], R[4]);
    int i;
    if (kb > 1e-12) {
        double s1[3], s2[3];
        s1[0] = atan2(-R[1], R[4]); s1[1] = atan2(sb, kb); s1[2] = atan2(-R[6], R[8]);
        s2[0] = atan2(R[1], -R[4]); s2[1] = atan2(sb, -kb); s2[2] = atan2(R[6], -R[8]);
        for (i = 0; i < 3; i++) {
            s1[i] = unwrap(s1[i], ref[i]);
            s2[i] = unwrap(s2[i], ref[i]);
        }
        memcpy(out, dist2(s1, ref) <= dist2(s2, ref) ? s1 : s2, 3 * sizeof(double));
    } else {
        /* gimbal lock, b = +-90 deg: only a + c (or a - c) is defined; keep c from ref.
         * R[0] = cos(a +- c), R[3] = sin(a +- c). */
        double sum = atan2(R[3], R[0]);
        out[1] = sb > 0 ? 0.5 * TNI_PI : -0.5 * TNI_PI;
        out[2] = ref[2];
        out[0] = sb > 0 ? sum - out[2] : sum + out[2];
        out[0] = unwrap(out[0], ref[0]);
        out[1] = unwrap(out[1], ref[1]);
    }
}

/* The link's rotation relative to its parent (tentou axes): the product of its DOF rotations,
 * first nearest the parent; the root's is its quaternion (identity for a fixed root). */
static void link_rotation(const tn_model *m, const double *q, int l, double R[9])
{
    static const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int k, root_q = m->floating ? 7 : 0;
    memcpy(R, I3, sizeof I3);
    if (l == 0) {
        if (m->floating)
            tni_quat_to_mat(q + 3, R);
        return;
    }
    for (k = 0; k < m->link_dof_num[l]; k++) {
        int j = m->link_dof_adr[l] + k;
        double th = m->dof_sign[j] * q[root_q + j], A[9];
        tni_axis_rot(m->dof_axis[j], cos(th), sin(th), A);
        tni_mat_mul(R, A, R);
    }
}

/* ---- hierarchy ---- */

int tn_bvh_end_site(const tn_model *m, int link, double local[3])
{
    double c[3], s[3], far = -1.0;
    int l, k, best = -1;
    tn_model_link_bounds(m, link, c, s);
    for (l = link + 1; l < m->nlink; l++)
        if (m->link_parent[l] == link)
            return 0;
    for (k = 0; k < 3; k++)
        if (s[k] > 0 && fabs(c[k]) + 0.5 * s[k] > far) {
            far = fabs(c[k]) + 0.5 * s[k];
            best = k;
        }
    if (best < 0) {
        for (k = 0; k < 3; k++)
            local[k] = 2.0 * m->link_com[link][k];
        return 1;
    }
    /* the segment runs from the joint through the box: its far face along the longest reach */
    for (k = 0; k < 3; k++)
        local[k] = c[k];
    local[best] += (c[best] < 0 ? -0.5 : 0.5) * s[best];
    return 1;
}

/* Depth-first order of the links, children in index order; returns the count. */
static int dfs_order(const tn_model *m, int l, int *order, int n)
{
    int c;
    order[n++] = l;
    for (c = l + 1; c < m->nlink; c++)
        if (m->link_parent[c] == l)
            n = dfs_order(m, c, order, n);
    return n;
}

/* A number for the file: fixed decimals, and never "-0.000...". */
static void put_num(FILE *f, const char *sep, double x, int decimals)
{
    if (fabs(x) < 0.5 * pow(10.0, -decimals))
        x = 0.0;
    fprintf(f, "%s%.*f", sep, decimals, x);
}

static void put_name(FILE *f, const char *name)
{
    const char *p;
    for (p = name; *p; p++) {
        char ch = *p;
        int ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                 ch == '_' || ch == '-' || ch == '.';
        fputc(ok ? ch : '_', f);
    }
}

static void indent(FILE *f, int depth)
{
    int i;
    for (i = 0; i < depth; i++)
        fputc('\t', f);
}

static void put_offset(FILE *f, int depth, const double v[3])
{
    double b[3];
    tn_bvh_from_world(v, b);
    indent(f, depth);
    fprintf(f, "OFFSET");
    put_num(f, " ", b[0], 8);
    put_num(f, " ", b[1], 8);
    put_num(f, " ", b[2], 8);
    fputc('\n', f);
}

/* One node and its subtree; '{' and '}' on lines of their own, as Blender's reader needs. */
static void put_node(FILE *f, const tn_model *m, int l, int depth)
{
    static const double zero[3] = {0, 0, 0};
    double end[3];
    int c;
    indent(f, depth);
    fputs(l == 0 ? "ROOT " : "JOINT ", f);
    put_name(f, m->link_name[l]);
    fputc('\n', f);
    indent(f, depth);
    fputs("{\n", f);
    put_offset(f, depth + 1, l == 0 ? zero : m->link_offset[l]);
    indent(f, depth + 1);
    fputs(l == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                 : "CHANNELS 3 Zrotation Xrotation Yrotation\n", f);
    for (c = l + 1; c < m->nlink; c++)
        if (m->link_parent[c] == l)
            put_node(f, m, c, depth + 1);
    if (tn_bvh_end_site(m, l, end)) {
        indent(f, depth + 1);
        fputs("End Site\n", f);
        indent(f, depth + 1);
        fputs("{\n", f);
        put_offset(f, depth + 2, end);
        indent(f, depth + 1);
        fputs("}\n", f);
    }
    indent(f, depth);
    fputs("}\n", f);
}

/* ---- motion ---- */

/* Fills q (nq) with frame k. */
typedef void (*frame_fn)(const void *ctx, const tn_model *m, long k, double *q);

/* When the link's DOF axes, in BVH axes, come in the channel order Z, X, Y (a part of it), its
 * DOF angles are one Euler solution: ref gets them (radians) and the decomposition picks that
 * branch exactly, so the curves are the joint angles themselves, past 90 and 180 degrees. */
static int dof_reference(const tn_model *m, const double *q, int l, double ref[3])
{
    int k, last = -1, root_q = m->floating ? 7 : 0;
    if (l == 0)
        return 0;
    ref[0] = ref[1] = ref[2] = 0.0;
    for (k = 0; k < m->link_dof_num[l]; k++) {
        /* the channel slot of a tentou axis is the axis itself: x is BVH Z (Zrotation, first),
         * y is BVH X (second), z is BVH Y (third) */
        int j = m->link_dof_adr[l] + k, s = m->dof_axis[j];
        if (s <= last)
            return 0;
        last = s;
        ref[s] = m->dof_sign[j] * q[root_q + j];
    }
    return 1;
}

/* One frame line: the channels of every node in depth-first order. prev holds each link's
 * previous Euler angles (radians) and is updated, so solutions stay continuous. */
static void put_frame(FILE *f, const tn_model *m, const int *order, const double *q,
                      double (*prev)[3])
{
    int i;
    for (i = 0; i < m->nlink; i++) {
        int l = order[i];
        double R[9], Rb[9], e[3], ref[3];
        if (l == 0) {
            double p[3] = {0, 0, 0};
            if (m->floating)
                tn_bvh_from_world(q, p);
            put_num(f, "", p[0], 8);
            put_num(f, " ", p[1], 8);
            put_num(f, " ", p[2], 8);
        }
        link_rotation(m, q, l, R);
        rot_to_bvh(R, Rb);
        euler_zxy(Rb, dof_reference(m, q, l, ref) ? ref : prev[l], e);
        memcpy(prev[l], e, sizeof e);
        put_num(f, " ", e[0] * RAD2DEG, 6);
        put_num(f, " ", e[1] * RAD2DEG, 6);
        put_num(f, " ", e[2] * RAD2DEG, 6);
    }
    fputc('\n', f);
}

static tn_status write_bvh(const char *path, const tn_model *m, frame_fn frame, const void *ctx,
                           long nframe, double frame_time, tn_error *err)
{
    tn_atomic_file out;
    double q[TN_MAX_NQ], prev[TN_MAX_LINKS][3];
    int order[TN_MAX_LINKS];
    tn_status st;
    long k;
    if (m->nlink < 1 || m->nbody != 1 + m->ndof)
        return tn_error_set(err, TN_ERR_MODEL, path, 0, 0, "the model is empty or not finished");
    for (k = 0; k < m->ndof; k++)
        if (m->dof_type[k] != TN_JOINT_REVOLUTE) /* BVH joints below the root only turn */
            return tn_error_set(err, TN_ERR_MODEL, path, 0, 0, "DOF '%s' is not revolute: a BVH "
                                "joint below the root has rotation channels only",
                                m->dof_name[k]);
        else if (m->dof_axis[k] == TN_AXIS_TILTED) /* channels turn about X, Y, Z only */
            return tn_error_set(err, TN_ERR_MODEL, path, 0, 0, "DOF '%s' turns about a tilted "
                                "axis (%.6g, %.6g, %.6g): a BVH joint's rotation channels turn "
                                "about its X, Y or Z axis only", m->dof_name[k],
                                m->dof_dir[k][0], m->dof_dir[k][1], m->dof_dir[k][2]);
    if (nframe < 1 || nframe > MAX_FRAMES)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "%ld frames (expected 1 to %ld)",
                            nframe, MAX_FRAMES);
    if (!(frame_time > 0) || !isfinite(frame_time))
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "the frame time must be positive");
    dfs_order(m, 0, order, 0);
    memset(prev, 0, sizeof prev);
    if ((st = tn_atomic_open(&out, path, err)))
        return st;
    fputs("HIERARCHY\n", out.fp);
    put_node(out.fp, m, 0, 0);
    fprintf(out.fp, "MOTION\nFrames: %ld\nFrame Time: %.9f\n", nframe, frame_time);
    for (k = 0; k < nframe; k++) {
        frame(ctx, m, k, q);
        put_frame(out.fp, m, order, q, prev);
    }
    return tn_atomic_commit(&out, err);
}

/* ---- frames from an array ---- */

static void array_frame(const void *ctx, const tn_model *m, long k, double *q)
{
    memcpy(q, (const double *)ctx + (size_t)k * (size_t)m->nq, (size_t)m->nq * sizeof *q);
}

/* Non-finite numbers and a zero quaternion would write garbage: refuse them. */
static tn_status check_pose(const tn_model *m, const double *q, const char *path, long k,
                            tn_error *err)
{
    int i;
    for (i = 0; i < m->nq; i++)
        if (!isfinite(q[i]))
            return tn_error_set(err, TN_ERR_NONFINITE, path, 0, 0,
                                "frame %ld has a non-finite coordinate %d", k + 1, i + 1);
    if (m->floating && q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6] < 1e-12)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "frame %ld has a zero root quaternion",
                            k + 1);
    return TN_OK;
}

tn_status tn_bvh_write_frames(const char *path, const tn_model *m, const double *q, long nframe,
                              double frame_time, tn_error *err)
{
    long k;
    tn_status st;
    for (k = 0; k < nframe; k++)
        if ((st = check_pose(m, q + (size_t)k * (size_t)m->nq, path, k, err)) != TN_OK)
            return st;
    return write_bvh(path, m, array_frame, q, nframe, frame_time, err);
}

/* ---- frames resampled from a trajectory ---- */

void tn_bvh_sample(const tn_model *m, const tn_trajectory *t, double time, double *q)
{
    int lo = 0, hi = t->nframe - 1, i, nq = m->nq;
    const double *a, *b;
    double u;
    if (t->nframe == 1 || time <= t->time[0]) {
        memcpy(q, t->q, (size_t)nq * sizeof *q);
        return;
    }
    if (time >= t->time[hi]) {
        memcpy(q, t->q + (size_t)hi * (size_t)nq, (size_t)nq * sizeof *q);
        return;
    }
    while (hi - lo > 1) { /* time[lo] <= time < time[hi] */
        int mid = lo + (hi - lo) / 2;
        if (t->time[mid] <= time)
            lo = mid;
        else
            hi = mid;
    }
    a = t->q + (size_t)lo * (size_t)nq;
    b = t->q + (size_t)hi * (size_t)nq;
    u = (time - t->time[lo]) / (t->time[hi] - t->time[lo]);
    for (i = 0; i < nq; i++)
        q[i] = a[i] + u * (b[i] - a[i]);
    if (m->floating) {
        /* slerp between unit quaternions, the shorter way round; nlerp when nearly equal */
        double qa[4], qb[4], na = 0, nb = 0, d = 0, wa, wb, n = 0;
        for (i = 0; i < 4; i++) {
            na += a[3 + i] * a[3 + i];
            nb += b[3 + i] * b[3 + i];
        }
        na = sqrt(na);
        nb = sqrt(nb);
        for (i = 0; i < 4; i++) {
            qa[i] = a[3 + i] / na;
            qb[i] = b[3 + i] / nb;
            d += qa[i] * qb[i];
        }
        if (d < 0) {
            d = -d;
            for (i = 0; i < 4; i++)
                qb[i] = -qb[i];
        }
        if (d > 0.9995) {
            wa = 1 - u;
            wb = u;
        } else {
            double th = acos(d), s = sin(th);
            wa = sin((1 - u) * th) / s;
            wb = sin(u * th) / s;
        }
        for (i = 0; i < 4; i++) {
            q[3 + i] = wa * qa[i] + wb * qb[i];
            n += q[3 + i] * q[3 + i];
        }
        n = sqrt(n);
        for (i = 0; i < 4; i++)
            q[3 + i] /= n;
    }
}

long tn_bvh_frame_count(const tn_trajectory *t, double fps)
{
    double span, n;
    if (t->nframe < 1 || !(fps > 0))
        return 0;
    span = t->time[t->nframe - 1] - t->time[0];
    n = floor((span + 1e-9) * fps);
    return n >= (double)MAX_FRAMES ? MAX_FRAMES + 1 : 1 + (long)n;
}

typedef struct resample_ctx {
    const tn_trajectory *t;
    double fps;
} resample_ctx;

static void resample_frame(const void *ctx, const tn_model *m, long k, double *q)
{
    const resample_ctx *c = ctx;
    tn_bvh_sample(m, c->t, c->t->time[0] + (double)k / c->fps, q);
}

tn_status tn_bvh_write(const char *path, const tn_model *m, const tn_trajectory *t, double fps,
                       tn_error *err)
{
    resample_ctx c;
    long k, n;
    tn_status st;
    if (!(fps > 0) || !(fps <= TN_BVH_MAX_FPS))
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                            "the frame rate must be above 0 and at most %g per second",
                            TN_BVH_MAX_FPS);
    if (t->nq != m->nq)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                            "the trajectory has %d coordinates but the model '%s' has %d", t->nq,
                            m->name, m->nq);
    if (t->nframe < 1)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "the trajectory has no frames");
    for (k = 0; k < t->nframe; k++) {
        if (!isfinite(t->time[k]) || (k > 0 && !(t->time[k] > t->time[k - 1])))
            return tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                                "the trajectory's time does not increase at frame %ld", k + 1);
        if ((st = check_pose(m, t->q + (size_t)k * (size_t)m->nq, path, k, err)) != TN_OK)
            return st;
    }
    n = tn_bvh_frame_count(t, fps);
    if (n > MAX_FRAMES)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                            "%g frames per second over %g s gives more than %ld frames", fps,
                            t->time[t->nframe - 1] - t->time[0], MAX_FRAMES);
    c.t = t;
    c.fps = fps;
    return write_bvh(path, m, resample_frame, &c, n, 1.0 / fps, err);
}

/* ---- positions for checks ---- */

void tn_bvh_joint_positions(const tn_model *m, tn_state *s, const double *q, double (*pos)[3])
{
    int l;
    memcpy(s->q, q, (size_t)m->nq * sizeof *q);
    tn_kinematics(m, s);
    for (l = 0; l < m->nlink; l++)
        tn_bvh_from_world(s->link_pos[l], pos[l]);
}
