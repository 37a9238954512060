/* Lanes: the forces of one evaluation -- joint passive torques, floor contact, pushes and PD
 * control -- term for term those of forces.c, passive.c and contact.c, branches as masks. */
#define TNI_LANES_IMPL
#include "lanes.h"

#if TNI_LANES

/* a += x where mask is set; elsewhere a is left exactly as it was */
#define ADD_WHERE(mask, a, x) ((a) = tnl_sel((mask), (a) + (x), (a)))

/* joint friction and limit torques (tn_passive_torques) into qfrc */
static void passive(const tn_model *m, tnl_state *s)
{
    int j;
    tnl_zero(s->qfrc, 6);
    for (j = 0; j < m->ndof; j++) {
        tnl_v q = s->q[7 + j], qd = s->v[6 + j], t = -m->dof_damping[j] * qd;
        double lo = m->dof_range[j][0], hi = m->dof_range[j][1];
        tnl_m below = (tnl_m)(q < lo), above = (tnl_m)(q > hi) & ~below;
        tnl_v t_lo = t + (m->dof_limit_stiffness[j] * (lo - q) - m->dof_limit_damping[j] * qd);
        tnl_v t_hi = t + (m->dof_limit_stiffness[j] * (hi - q) - m->dof_limit_damping[j] * qd);
        s->qfrc[6 + j] = tnl_sel(below, t_lo, tnl_sel(above, t_hi, t));
    }
}

/* PD torques toward the lane's keyframe, or the standing hold before the onset
 * (tn_control_torques), added to qfrc */
static void control(const tn_scenario *sc, tnl_state *s)
{
    const tn_model *m = &sc->model;
    const tn_control *c = &sc->control;
    tnl_m react = (tnl_m)(s->time >= c->onset);
    int j;
    for (j = 0; j < m->ndof; j++) {
        tnl_v q = s->q[7 + j], qd = s->v[6 + j], f, lim = tnl_all(m->dof_torque_limit[j]);
        tnl_v reflex = s->kp[j] * (s->target[j] - q) + c->kv[j] * (0.0 - qd);
        tnl_v hold = c->stand_kp[j] * (c->stand_target[j] - q) - c->stand_kv[j] * qd;
        f = tnl_sel(react, reflex, hold);
        if (m->dof_torque_limit[j] > 0) {
            tnl_m over = (tnl_m)(f > lim);
            f = tnl_sel(over, lim, tnl_sel((tnl_m)(f < -lim), -lim, f));
        }
        s->qfrc[6 + j] += f;
    }
}

/* a force on a link at a world point (add_point_force), where mask is set */
static void point_force(const tn_model *m, tnl_state *s, int l, const tnl_v p[3],
                        const tnl_v f[3], tnl_m mask)
{
    const tnl_v *origin = s->p[m->link_body[l]];
    tnl_v d[3], t[3];
    d[0] = p[0] - origin[0];
    d[1] = p[1] - origin[1];
    d[2] = p[2] - origin[2];
    tnl_cross(d, f, t);
    ADD_WHERE(mask, s->xfrc[l][0], f[0]);
    ADD_WHERE(mask, s->xfrc[l][1], f[1]);
    ADD_WHERE(mask, s->xfrc[l][2], f[2]);
    ADD_WHERE(mask, s->xfrc[l][3], t[0]);
    ADD_WHERE(mask, s->xfrc[l][4], t[1]);
    ADD_WHERE(mask, s->xfrc[l][5], t[2]);
}

/* the pushes of the scenario, each on or off for a whole step by the step's start time */
static void pushes(const tn_scenario *sc, tnl_state *s)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep;
    int i;
    for (i = 0; i < sc->npush && i < TN_MAX_PUSHES; i++) {
        const tn_push *p = &sc->push[i];
        const tnl_v *R, *origin;
        tnl_v t = s->step_start, w[3], f[3];
        tnl_m on;
        if (p->link < 0 || p->link >= m->nlink)
            continue;
        on = ~((tnl_m)(t < p->start - 0.5 * h) | (tnl_m)(t >= p->start + p->duration - 0.5 * h));
        if (!tnl_any(on))
            continue;
        R = s->R[m->link_body[p->link]];
        origin = s->p[m->link_body[p->link]];
        tnl_all3(p->point, w);
        tnl_mat_vec(R, w, w);
        w[0] = origin[0] + w[0];
        w[1] = origin[1] + w[1];
        w[2] = origin[2] + w[2];
        f[0] = tnl_all(p->force[0]);
        f[1] = tnl_all(p->force[1]);
        f[2] = tnl_all(p->force[2]);
        point_force(m, s, p->link, w, f, on);
    }
}

/* Link l's box in world (contact.c's box_in_world); returns its lowest corner's height. */
static tnl_v box_in_world(const tn_model *m, const tnl_state *s, int l, tnl_v centre[3],
                          tnl_v axis[3][3])
{
    const tnl_v *R = s->R[m->link_body[l]], *origin = s->p[m->link_body[l]];
    int a;
    tnl_all3(m->link_box_center[l], centre);
    tnl_mat_vec(R, centre, centre);
    for (a = 0; a < 3; a++) {
        double h = 0.5 * m->link_box_size[l][a];
        centre[a] += origin[a];
        axis[a][0] = R[a] * h; axis[a][1] = R[3 + a] * h; axis[a][2] = R[6 + a] * h;
    }
    return centre[2] - tnl_fabs(axis[0][2]) - tnl_fabs(axis[1][2]) - tnl_fabs(axis[2][2]);
}

/* Floor forces at the box corners (tn_contact_forces). With `apply` they go into xfrc (a
 * stage); without, only the end state's corner positions and normal forces are kept. */
static void contact(const tn_model *m, tnl_state *s, int apply)
{
    const tn_options *o = &m->opt;
    int l, k, a;
    for (l = 0; l < m->nlink; l++) {
        const tnl_v *R = s->R[m->link_body[l]];
        const tnl_v *vel = s->vel[m->link_body[l]];
        tnl_v centre[3], axis[3][3], low, total = tnl_all(0.0);
        tnl_m near;
        for (k = 0; k < TN_BOX_CORNERS; k++)
            s->corner_fz[l][k] = tnl_all(0.0);
        s->floor_fz[l] = total;
        if (m->link_box_size[l][0] <= 0)
            continue;
        low = box_in_world(m, s, l, centre, axis);
        near = ~(tnl_m)(low >= o->floor_height);
        if (!tnl_any(near))
            continue;
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            tnl_v p[3], v[3], vb[3], f[3], fn, depth, fx, fy, ft, cap, vt, g, slide[2];
            tnl_m touch, pushing, stuck, capped;
            double local[3];
            p[0] = centre[0]; p[1] = centre[1]; p[2] = centre[2];
            for (a = 0; a < 3; a++) {
                double sg = (k >> a) & 1 ? 1.0 : -1.0;
                p[0] += sg * axis[a][0];
                p[1] += sg * axis[a][1];
                p[2] += sg * axis[a][2];
                local[a] = m->link_box_center[l][a] +
                           ((k >> a) & 1 ? 0.5 : -0.5) * m->link_box_size[l][a];
            }
            s->corner_xy[l][k][0] = p[0];
            s->corner_xy[l][k][1] = p[1];
            depth = o->floor_height - p[2];
            touch = near & ~(tnl_m)(depth <= 0.0);
            if (!tnl_any(touch))
                continue;
            /* the corner's velocity (tni_link_point_velocity) */
            tnl_all3(local, vb);
            tnl_cross(vel, vb, vb);
            vb[0] += vel[3]; vb[1] += vel[4]; vb[2] += vel[5];
            tnl_mat_vec(R, vb, v);
            fn = o->floor_stiffness * depth - o->floor_damping * v[2];
            pushing = touch & ~(tnl_m)(fn <= 0.0);
            if (!tnl_any(pushing))
                continue;
            /* stuck: the spring to the anchor, saturating at mu fn */
            stuck = s->stuck[l][k];
            fx = -o->floor_stiffness * (p[0] - s->anchor[l][k][0]) - o->floor_damping * v[0];
            fy = -o->floor_stiffness * (p[1] - s->anchor[l][k][1]) - o->floor_damping * v[1];
            ft = tnl_sqrt(fx * fx + fy * fy);
            cap = o->floor_friction * fn;
            capped = (tnl_m)(ft > cap);
            if (tnl_any(capped & stuck & pushing)) {
                fx = tnl_sel(capped, fx * (cap / ft), fx);
                fy = tnl_sel(capped, fy * (cap / ft), fy);
            }
            /* first touch: regularized Coulomb (rare: the touch is anchored at the step's end) */
            slide[0] = slide[1] = tnl_all(0.0);
            if (tnl_any(pushing & ~stuck)) {
                vt = tnl_sqrt(v[0] * v[0] + v[1] * v[1]);
                g = o->floor_friction * fn / tnl_sel((tnl_m)(vt > o->floor_slip), vt,
                                                     tnl_all(o->floor_slip));
                slide[0] = -g * v[0];
                slide[1] = -g * v[1];
            }
            f[0] = tnl_sel(pushing, tnl_sel(stuck, fx, slide[0]), tnl_all(0.0));
            f[1] = tnl_sel(pushing, tnl_sel(stuck, fy, slide[1]), tnl_all(0.0));
            f[2] = tnl_sel(pushing, fn, tnl_all(0.0));
            s->corner_fz[l][k] = f[2];
            ADD_WHERE(pushing, total, f[2]);
            if (apply)
                point_force(m, s, l, p, f, pushing);
        }
        s->floor_fz[l] = total;
    }
}

void tnl_forces(const tn_scenario *sc, tnl_state *s)
{
    const tn_model *m = &sc->model;
    int i;
    tnl_zero(s->xfrc[0], 6 * m->nlink);
    passive(m, s);
    if (m->opt.floor_enabled)
        contact(m, s, 1);
    for (i = 0; i < m->nv; i++)
        s->qfrc[i] += 0.0; /* the caller's torques of tn_input: none, but added as there */
    pushes(sc, s);
    control(sc, s);
}

void tnl_contact_end(const tn_model *m, tnl_state *s)
{
    const tn_options *o = &m->opt;
    int l, k;
    if (!o->floor_enabled)
        return;
    contact(m, s, 0);
    /* tni_contact_commit */
    for (l = 0; l < m->nlink; l++)
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            const tnl_v *p = s->corner_xy[l][k];
            tnl_v fz = s->corner_fz[l][k], *a = s->anchor[l][k], dx, dy, d, cap;
            tnl_m off = (tnl_m)(fz <= 0.0), was = s->stuck[l][k], move;
            if (!tnl_any(~off | was))
                continue;
            dx = p[0] - a[0];
            dy = p[1] - a[1];
            d = tnl_sqrt(dx * dx + dy * dy);
            cap = o->floor_friction * fz / o->floor_stiffness;
            move = ~off & was & (tnl_m)(d > cap);
            /* a new touch anchors where it is; a sliding one drags its anchor */
            a[0] = tnl_sel(~off & ~was, p[0], tnl_sel(move, p[0] - dx * cap / d, a[0]));
            a[1] = tnl_sel(~off & ~was, p[1], tnl_sel(move, p[1] - dy * cap / d, a[1]));
            s->stuck[l][k] = ~off;
        }
}

#endif
