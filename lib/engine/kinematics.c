/* Forward kinematics: body transforms, world poses and spatial velocities. */
#include "tentou/dynamics.h"
#include "internal.h"
#include "spatial.h"
#include "trig.h"

/* Fills the per-body scratch (cs, r, R, p, vel, c) from q and v. */
void tni_kinematics_bodies(const tn_model *m, tn_state *s)
{
    const double *q = s->q, *v = s->v;
    int root_q = m->floating ? 7 : 0, root_v = m->floating ? 6 : 0;
    int b;

    /* the root: free (position + quaternion, body-frame velocity) or fixed at the origin */
    if (m->floating) {
        tni_quat_to_mat(q + 3, s->work.R[0]);
        s->work.p[0][0] = q[0]; s->work.p[0][1] = q[1]; s->work.p[0][2] = q[2];
        s->work.vel[0][0] = v[3]; s->work.vel[0][1] = v[4]; s->work.vel[0][2] = v[5];
        s->work.vel[0][3] = v[0]; s->work.vel[0][4] = v[1]; s->work.vel[0][5] = v[2];
    } else {
        static const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        memcpy(s->work.R[0], I3, sizeof I3);
        memset(s->work.p[0], 0, sizeof s->work.p[0]);
        memset(s->work.vel[0], 0, sizeof s->work.vel[0]);
    }
    memset(s->work.c[0], 0, sizeof s->work.c[0]);

    /* each body rotates about one axis of its own frame (Featherstone 4.2, revolute) */
    for (b = 1; b < m->nbody; b++) {
        int p = m->body_parent[b], k = m->body_axis[b], i = (k + 1) % 3, j = (k + 2) % 3, a;
        double th = m->body_sign[b] * q[root_q + b - 1];
        double qd = m->body_sign[b] * v[root_v + b - 1];
        double c, sn, *vel = s->work.vel[b], *cc = s->work.c[b];
        const double *Rp = s->work.R[p];
        double *R = s->work.R[b];
        tni_sincos(th, &sn, &c);
        s->work.cs[b][0] = c;
        s->work.cs[b][1] = sn;
        memcpy(s->work.r[b], m->body_offset[b], sizeof s->work.r[b]);
        /* R = Rp Rk(th): columns i and j turn, column k stays */
        for (a = 0; a < 3; a++) {
            R[3 * a + k] = Rp[3 * a + k];
            R[3 * a + i] = c * Rp[3 * a + i] + sn * Rp[3 * a + j];
            R[3 * a + j] = -sn * Rp[3 * a + i] + c * Rp[3 * a + j];
        }
        if (m->body_shifted[b]) {
            double rw[3];
            tni_mat_vec(Rp, s->work.r[b], rw);
            s->work.p[b][0] = s->work.p[p][0] + rw[0];
            s->work.p[b][1] = s->work.p[p][1] + rw[1];
            s->work.p[b][2] = s->work.p[p][2] + rw[2];
            tni_motion_to_child_axis(k, c, sn, s->work.r[b], s->work.vel[p], vel);
        } else {
            memcpy(s->work.p[b], s->work.p[p], sizeof s->work.p[b]);
            tni_rot_axis(k, c, -sn, s->work.vel[p], vel);
            tni_rot_axis(k, c, -sn, s->work.vel[p] + 3, vel + 3);
        }
        vel[k] += qd;
        /* c = vel x S qd, S = e_k (angular): w x (qd e_k) has w_j qd at i and -w_i qd at j */
        cc[k] = cc[3 + k] = 0.0;
        cc[i] = vel[j] * qd;
        cc[j] = -vel[i] * qd;
        cc[3 + i] = vel[3 + j] * qd;
        cc[3 + j] = -vel[3 + i] * qd;
    }
}

/* The bodies, then the per-link outputs. */
void tn_kinematics(const tn_model *m, tn_state *s)
{
    int l;
    tni_kinematics_bodies(m, s);
    for (l = 0; l < m->nlink; l++) {
        int bl = m->link_body[l];
        const double *R = s->work.R[bl], *vel = s->work.vel[bl];
        memcpy(s->link_rot[l], R, sizeof s->link_rot[l]);
        memcpy(s->link_pos[l], s->work.p[bl], sizeof s->link_pos[l]);
        tni_mat_vec(R, vel + 3, s->link_vel[l]);
        tni_mat_vec(R, vel, s->link_vel[l] + 3);
    }
}

void tni_link_point(const tn_model *m, const tn_state *s, int l, const double local[3],
                    double world[3])
{
    int b = m->link_body[l];
    const double *R = s->work.R[b], *p = s->work.p[b];
    double t[3];
    tni_mat_vec(R, local, t);
    world[0] = p[0] + t[0];
    world[1] = p[1] + t[1];
    world[2] = p[2] + t[2];
}

void tni_link_point_velocity(const tn_model *m, const tn_state *s, int l, const double local[3],
                             double v[3])
{
    int b = m->link_body[l];
    const double *vel = s->work.vel[b];
    double vb[3];
    /* body-frame velocity of the point: v_origin + w x local, then to world */
    tni_cross(vel, local, vb);
    vb[0] += vel[3]; vb[1] += vel[4]; vb[2] += vel[5];
    tni_mat_vec(s->work.R[b], vb, v);
}

void tn_point_world(const tn_model *m, const tn_state *s, int link, const double local[3],
                    double world[3])
{
    double t[3];
    (void)m;
    tni_mat_vec(s->link_rot[link], local, t);
    world[0] = s->link_pos[link][0] + t[0];
    world[1] = s->link_pos[link][1] + t[1];
    world[2] = s->link_pos[link][2] + t[2];
}

void tn_point_velocity(const tn_model *m, const tn_state *s, int link, const double world[3],
                       double vel[3])
{
    double d[3], t[3];
    (void)m;
    d[0] = world[0] - s->link_pos[link][0];
    d[1] = world[1] - s->link_pos[link][1];
    d[2] = world[2] - s->link_pos[link][2];
    tni_cross(s->link_vel[link] + 3, d, t);
    vel[0] = s->link_vel[link][0] + t[0];
    vel[1] = s->link_vel[link][1] + t[1];
    vel[2] = s->link_vel[link][2] + t[2];
}

void tn_com(const tn_model *m, const tn_state *s, double com[3])
{
    double acc[3] = {0, 0, 0}, w[3];
    int l;
    for (l = 0; l < m->nlink; l++) {
        tn_point_world(m, s, l, m->link_com[l], w);
        acc[0] += m->link_mass[l] * w[0];
        acc[1] += m->link_mass[l] * w[1];
        acc[2] += m->link_mass[l] * w[2];
    }
    com[0] = acc[0] / m->total_mass;
    com[1] = acc[1] / m->total_mass;
    com[2] = acc[2] / m->total_mass;
}
