/* Forward kinematics: body transforms, world poses and spatial velocities. */
#include "tentou/dynamics.h"
#include "internal.h"
#include "spatial.h"
#include "step1.h"

void tni_kinematics_bodies(const tn_model *m, tn_state *s)
{
    tw_kinematics_bodies(m, s);
}

/* The bodies, then the per-link outputs. */
void tn_kinematics(const tn_model *m, tn_state *s)
{
    step1_kinematics(m, s);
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
