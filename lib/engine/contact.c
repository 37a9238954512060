/* Floor contact (the paper's 3.6): box corners below the floor get a one-sided spring-damper
 * normal force and Coulomb friction. Friction sticks through a tangential spring to an anchor
 * on the floor, so a resting foot holds still instead of creeping; past mu * normal the anchor
 * slides. Anchors change only between steps (tni_contact_commit), never inside RK4 stages.
 * No link-link contact: the paper's choice. */
#include "internal.h"
#include "spatial.h"

/* corner k of a box: bit 0, 1, 2 select the -/+ half of x, y, z */
static void box_corner(const tn_model *m, int l, int k, double out[3])
{
    int a;
    for (a = 0; a < 3; a++)
        out[a] = m->link_box_center[l][a] +
                 ((k >> a) & 1 ? 0.5 : -0.5) * m->link_box_size[l][a];
}

/* Link l's box in world from the body scratch: its centre, its three half edges (axis[a] along
 * the box's axis a); returns the height of its lowest corner. */
static double box_in_world(const tn_model *m, const tn_state *s, int l, double centre[3],
                           double axis[3][3])
{
    const double *R = s->work.R[m->link_body[l]], *origin = s->work.p[m->link_body[l]];
    int a;
    tni_mat_vec(R, m->link_box_center[l], centre);
    for (a = 0; a < 3; a++) {
        double h = 0.5 * m->link_box_size[l][a];
        centre[a] += origin[a];
        axis[a][0] = R[a] * h; axis[a][1] = R[3 + a] * h; axis[a][2] = R[6 + a] * h;
    }
    return centre[2] - fabs(axis[0][2]) - fabs(axis[1][2]) - fabs(axis[2][2]);
}

double tni_lowest_corner(const tn_model *m, const tn_state *s)
{
    double low = HUGE_VAL, centre[3], axis[3][3];
    int l;
    for (l = 0; l < m->nlink; l++)
        if (m->link_box_size[l][0] > 0) {
            double z = box_in_world(m, s, l, centre, axis);
            if (z < low)
                low = z;
        }
    return low;
}

int tn_contact_forces(const tn_model *m, tn_state *s)
{
    const tn_options *o = &m->opt;
    int l, k, a, touching = 0;
    if (!o->floor_enabled)
        return 0;
    for (l = 0; l < m->nlink; l++) {
        double *total = s->link_floor_force[l];
        const double *origin = s->work.p[m->link_body[l]];
        double centre[3], axis[3][3], low;
        total[0] = total[1] = total[2] = 0.0;
        memset(s->contact_force[l], 0, sizeof s->contact_force[l]);
        if (m->link_box_size[l][0] <= 0)
            continue;
        low = box_in_world(m, s, l, centre, axis);
        if (low >= o->floor_height)
            continue;
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            double *p = s->contact_pos[l][k], local[3], v[3], f[3], fn, depth;
            /* corner k: bit a picks the -/+ half edge along the box's axis a */
            p[0] = centre[0]; p[1] = centre[1]; p[2] = centre[2];
            for (a = 0; a < 3; a++) {
                double sg = (k >> a) & 1 ? 1.0 : -1.0;
                p[0] += sg * axis[a][0];
                p[1] += sg * axis[a][1];
                p[2] += sg * axis[a][2];
            }
            depth = o->floor_height - p[2];
            if (depth <= 0.0)
                continue;
            box_corner(m, l, k, local);
            tni_link_point_velocity(m, s, l, local, v); /* only for corners that touch */
            fn = o->floor_stiffness * depth - o->floor_damping * v[2];
            if (fn <= 0.0)
                continue; /* the floor never pulls */
            if (s->contact_stuck[l][k]) {
                /* stick spring to the anchor, saturating at mu * fn */
                double fx = -o->floor_stiffness * (p[0] - s->contact_anchor[l][k][0]) -
                            o->floor_damping * v[0];
                double fy = -o->floor_stiffness * (p[1] - s->contact_anchor[l][k][1]) -
                            o->floor_damping * v[1];
                double ft = sqrt(fx * fx + fy * fy), cap = o->floor_friction * fn;
                if (ft > cap) {
                    fx *= cap / ft;
                    fy *= cap / ft;
                }
                f[0] = fx;
                f[1] = fy;
            } else {
                /* first touch: regularized Coulomb until the anchor is set */
                double vt = sqrt(v[0] * v[0] + v[1] * v[1]);
                double g = o->floor_friction * fn / (vt > o->floor_slip ? vt : o->floor_slip);
                f[0] = -g * v[0];
                f[1] = -g * v[1];
            }
            f[2] = fn;
            memcpy(s->contact_force[l][k], f, sizeof f);
            total[0] += f[0];
            total[1] += f[1];
            total[2] += f[2];
            {
                double d[3] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]}, t[3];
                tni_cross(d, f, t);
                s->xfrc[l][0] += f[0]; s->xfrc[l][1] += f[1]; s->xfrc[l][2] += f[2];
                s->xfrc[l][3] += t[0]; s->xfrc[l][4] += t[1]; s->xfrc[l][5] += t[2];
            }
            touching++;
        }
    }
    return touching;
}

void tni_contact_commit(const tn_model *m, tn_state *s)
{
    const tn_options *o = &m->opt;
    int l, k;
    if (!o->floor_enabled)
        return;
    for (l = 0; l < m->nlink; l++)
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            const double *p = s->contact_pos[l][k], *f = s->contact_force[l][k];
            double *a = s->contact_anchor[l][k], dx, dy, d, cap;
            if (f[2] <= 0.0) {
                s->contact_stuck[l][k] = 0; /* lifted off: the next touch starts afresh */
                continue;
            }
            if (!s->contact_stuck[l][k]) {
                a[0] = p[0];
                a[1] = p[1];
                s->contact_stuck[l][k] = 1;
                continue;
            }
            /* sliding: drag the anchor so that the spring alone carries mu * fn */
            dx = p[0] - a[0];
            dy = p[1] - a[1];
            d = sqrt(dx * dx + dy * dy);
            cap = o->floor_friction * f[2] / o->floor_stiffness;
            if (d > cap) {
                a[0] = p[0] - dx * cap / d;
                a[1] = p[1] - dy * cap / d;
            }
        }
}
