/* Stage: forward kinematics of the bodies (Featherstone 4.2, revolute), written once for every
 * width (width.h). The includer defines TW_STATE, the state type of its width: tn_state for
 * one state, the lanes' state for several; both have the fields used here (q, v, work.*). */
#ifndef TENTOU_STAGE_KINEMATICS_H
#define TENTOU_STAGE_KINEMATICS_H

#include "tentou/model.h"
#include "stage_spatial.h"

/* The joint's motion subspace S of body b about a coordinate axis k: the index of its unit
 * vector in [angular; linear] -- e_k for a turn about axis k, e_{3+k} for a slide along it.
 * Kinematics, ABA, RNEA and CRBA all ask this or, for any axis, the three below (with
 * tw_jcalc, the joint routine of Featherstone 4.4 / RBDL's jcalc). */
TW_INLINE int tw_subspace(const tn_model *m, int b)
{
    return m->body_axis[b] + (m->body_type[b] == TN_JOINT_PRISMATIC ? 3 : 0);
}

/* S of body b as a 6-vector: [u; 0] for a turn about the unit direction u, [0; u] for a slide */
TW_INLINE void tw_subspace_vec(const tn_model *m, int b, tw S[6])
{
    int i, lin = m->body_type[b] == TN_JOINT_PRISMATIC ? 3 : 0;
    for (i = 0; i < 6; i++)
        S[i] = tw_all(0.0);
    for (i = 0; i < 3; i++)
        S[lin + i] = tw_all(m->body_dir[b][i]);
}

/* S^T f (f a force); a plain pick for a coordinate axis */
TW_INLINE tw tw_subspace_dot(const tn_model *m, int b, const tw f[6])
{
    const double *u = m->body_dir[b];
    const tw *g = f + (m->body_type[b] == TN_JOINT_PRISMATIC ? 3 : 0);
    if (m->body_axis[b] != TW_TILTED)
        return f[tw_subspace(m, b)];
    return u[0] * g[0] + u[1] * g[1] + u[2] * g[2];
}

/* a += S x (a a motion); a plain add for a coordinate axis */
TW_INLINE void tw_subspace_add(const tn_model *m, int b, tw a[6], tw x)
{
    const double *u = m->body_dir[b];
    tw *g = a + (m->body_type[b] == TN_JOINT_PRISMATIC ? 3 : 0);
    if (m->body_axis[b] != TW_TILTED) {
        a[tw_subspace(m, b)] += x;
        return;
    }
    g[0] += u[0] * x;
    g[1] += u[1] * x;
    g[2] += u[2] * x;
}

/* The joint routine: body b's transform from its parent for coordinate x = sign q about or
 * along axis k -- the cosine and sine of its turn (1, 0 for a slide) into work.cs, its origin
 * in the parent frame into work.r (body_offset, plus x along k for a slide). A tilted axis
 * (TW_TILTED, direction u = body_dir) turns by Rodrigues' formula from the same cosine and
 * sine (stage_spatial.h) and slides by x u. */
TW_INLINE void tw_jcalc(int k, const tn_model *m, TW_STATE *s, int b, tw x)
{
    tw_all3(m->body_offset[b], s->work.body[b].r);
    if (m->body_type[b] == TN_JOINT_PRISMATIC) {
        s->work.body[b].cs[0] = tw_all(1.0);
        s->work.body[b].cs[1] = tw_all(0.0);
        if (k == TW_TILTED) {
            const double *u = m->body_dir[b];
            s->work.body[b].r[0] += u[0] * x;
            s->work.body[b].r[1] += u[1] * x;
            s->work.body[b].r[2] += u[2] * x;
        } else {
            s->work.body[b].r[k] += x;
        }
    } else {
        tw_sincos(x, &s->work.body[b].cs[1], &s->work.body[b].cs[0]);
    }
}

/* body b, turning about or sliding along its own axis k (a constant here) by its DOF, its
 * joint routine (tw_jcalc) already run */
TW_INLINE void tw_body_kinematics(int k, const tn_model *m, TW_STATE *s, int b, int rv)
{
    int p = m->body_parent[b], i = (k + 1) % 3, j = (k + 2) % 3, a;
    tw qd = m->body_sign[b] * s->v[rv + b - 1];
    tw c, sn, *vel = s->work.body[b].vel, *cc = s->work.body[b].c, *R = s->work.body[b].R;
    const tw *Rp = s->work.body[p].R;
    const double *u = m->body_dir[b];
    c = s->work.body[b].cs[0];
    sn = s->work.body[b].cs[1];
    if (k == TW_TILTED) { /* R = Rp Q(th), Q Rodrigues' matrix about u */
        tw Q[9];
        tw_tilted_rot(u, c, sn, Q);
        for (a = 0; a < 3; a++) {
            int e;
            for (e = 0; e < 3; e++)
                R[3 * a + e] = Rp[3 * a] * Q[e] + Rp[3 * a + 1] * Q[3 + e] +
                               Rp[3 * a + 2] * Q[6 + e];
        }
    } else {
        /* R = Rp Rk(th): columns i and j turn, column k stays */
        for (a = 0; a < 3; a++) {
            R[3 * a + k] = Rp[3 * a + k];
            R[3 * a + i] = c * Rp[3 * a + i] + sn * Rp[3 * a + j];
            R[3 * a + j] = -sn * Rp[3 * a + i] + c * Rp[3 * a + j];
        }
    }
    TW_OFFSET_DISPATCH(m->body_shifted[b], tw_offset_place, Rp, s->work.body[b].r,
                       s->work.body[p].p, s->work.body[b].p);
    tw_motion_to_child(k, m->body_shifted[b], u, c, sn, s->work.body[b].r, s->work.body[p].vel,
                       vel);
    if (k == TW_TILTED) {
        /* vel += S qd; c = vel x S qd with S qd = [d; 0] (turn) or [0; d] (slide), d = u qd */
        tw d[3], t[3];
        int lin = m->body_type[b] == TN_JOINT_PRISMATIC;
        d[0] = u[0] * qd; d[1] = u[1] * qd; d[2] = u[2] * qd;
        for (a = 0; a < 3; a++)
            vel[3 * lin + a] += d[a];
        tw_cross(vel, d, t); /* w x d */
        if (lin) {
            cc[0] = cc[1] = cc[2] = tw_all(0.0);
            cc[3] = t[0]; cc[4] = t[1]; cc[5] = t[2];
        } else {
            cc[0] = t[0]; cc[1] = t[1]; cc[2] = t[2];
            tw_cross(vel + 3, d, cc + 3); /* v x d */
        }
        return;
    }
    if (m->body_type[b] == TN_JOINT_PRISMATIC) {
        /* c = vel x S qd, S = e_k linear: [0; w x qd e_k] */
        vel[3 + k] += qd;
        cc[0] = cc[1] = cc[2] = cc[3 + k] = tw_all(0.0);
        cc[3 + i] = vel[j] * qd;
        cc[3 + j] = -vel[i] * qd;
        return;
    }
    vel[k] += qd;
    /* c = vel x S qd, S = e_k (angular): w x (qd e_k) has w_j qd at i and -w_i qd at j */
    cc[k] = cc[3 + k] = tw_all(0.0);
    cc[i] = vel[j] * qd;
    cc[j] = -vel[i] * qd;
    cc[3 + i] = vel[3 + j] * qd;
    cc[3 + j] = -vel[3 + i] * qd;
}

/* The per-body scratch (cs, R, p, vel, c) from q and v. */
static inline void tw_kinematics_bodies(const tn_model *m, TW_STATE *s)
{
    const tw *q = s->q, *v = s->v;
    int b, i;
#ifdef TW_CONTACT_REUSE
    s->work.contact_current = 0; /* the points' scratch (stage_forces.h) is of other kinematics */
#endif
    /* the root: free (position + quaternion, body-frame velocity) or fixed at the origin */
    if (m->floating) {
        tw_quat_to_mat(q + 3, s->work.body[0].R);
        s->work.body[0].p[0] = q[0]; s->work.body[0].p[1] = q[1]; s->work.body[0].p[2] = q[2];
        s->work.body[0].vel[0] = v[3]; s->work.body[0].vel[1] = v[4]; s->work.body[0].vel[2] = v[5];
        s->work.body[0].vel[3] = v[0]; s->work.body[0].vel[4] = v[1]; s->work.body[0].vel[5] = v[2];
    } else {
        for (i = 0; i < 9; i++)
            s->work.body[0].R[i] = tw_all(i % 4 == 0 ? 1.0 : 0.0);
        for (i = 0; i < 3; i++)
            s->work.body[0].p[i] = tw_all(0.0);
        for (i = 0; i < 6; i++)
            s->work.body[0].vel[i] = tw_all(0.0);
    }
    for (i = 0; i < 6; i++)
        s->work.body[0].c[i] = tw_all(0.0);
    /* the joint routine of every body first: their sines and cosines do not depend on each
     * other, so the processor overlaps them, as it cannot along the chain of rotations */
    for (b = 1; b < m->nbody; b++)
        TW_AXIS_DISPATCH(m->body_axis[b], tw_jcalc, m, s, b,
                         m->body_sign[b] * q[(m->floating ? 7 : 0) + b - 1]);
    for (b = 1; b < m->nbody; b++)
        TW_AXIS_DISPATCH(m->body_axis[b], tw_body_kinematics, m, s, b, m->floating ? 6 : 0);
}

/* The world velocity of a point given in link l's frame (local), from the body scratch. */
TW_INLINE void tw_link_point_velocity(const tn_model *m, const TW_STATE *s, int l,
                                      const tw local[3], tw v[3])
{
    int b = m->link_body[l];
    const tw *vel = s->work.body[b].vel;
    tw vb[3];
    /* body-frame velocity of the point: v_origin + w x local, then to world */
    tw_cross(vel, local, vb);
    vb[0] += vel[3]; vb[1] += vel[4]; vb[2] += vel[5];
    tw_mat_vec(s->work.body[b].R, vb, v);
}

/* The fastest speed of any link's centre of mass (m/s), from the body scratch: the
 * episode's "still moving" test. As tn_point_world then tn_point_velocity would compute it
 * from the link outputs of tn_kinematics (the link's pose is its body's). */
static inline tw tw_max_link_speed(const tn_model *m, const TW_STATE *s)
{
    tw top = tw_all(0.0);
    int l;
    for (l = 0; l < m->nlink; l++) {
        int b = m->link_body[l];
        const tw *R = s->work.body[b].R, *p = s->work.body[b].p, *vel = s->work.body[b].vel;
        tw c[3], d[3], lin[3], ang[3], t[3], v[3], sp;
        tw_all3(m->link_com[l], t);
        tw_mat_vec(R, t, t);
        c[0] = p[0] + t[0]; c[1] = p[1] + t[1]; c[2] = p[2] + t[2];
        tw_mat_vec(R, vel + 3, lin);
        tw_mat_vec(R, vel, ang);
        d[0] = c[0] - p[0]; d[1] = c[1] - p[1]; d[2] = c[2] - p[2];
        tw_cross(ang, d, t);
        v[0] = lin[0] + t[0]; v[1] = lin[1] + t[1]; v[2] = lin[2] + t[2];
        sp = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        top = tw_sel(TW_GT(sp, top), sp, top);
    }
    return tw_sqrt(top);
}

#endif
