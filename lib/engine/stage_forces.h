/* Stage: the forces of one evaluation, written once for every width (width.h): joint passive
 * torques (the paper's 3.4, 3.5), PD control toward a keyframe (4.1), floor contact at the
 * points of the contact geometries (3.6), the caller's torques and point forces, pushes.
 * TW_STATE as in stage_kinematics.h, which also defines tw_contact_list_clear and
 * tw_record_contact (the one-by-one state lists its contacts; the lanes keep none); the body
 * scratch must be current.
 *
 * Floor contact: geometry points below the floor (a box's corners, the lowest point of a
 * sphere or of each end of a capsule) get a one-sided spring-damper normal force and
 * Coulomb friction. Friction sticks through a tangential spring to an anchor on the floor, so
 * a resting foot holds still instead of creeping; past mu * normal the anchor slides. Anchors
 * change only between steps (tw_contact_commit), never inside RK4 stages. No link-link
 * contact: the paper's choice. */
#ifndef TENTOU_STAGE_FORCES_H
#define TENTOU_STAGE_FORCES_H

#include "tentou/dynamics.h"
#include "stage_kinematics.h"

/* DOF j's movable range, side 0 (min) or 1 (max): the model's, or a lane's own where the
 * state carries each lane's (the lanes' state defines TW_LANE_RANGES: GAs of several age
 * groups share the lanes, lib/evolve/fitness_shared.c) */
#ifdef TW_LANE_RANGES
#define TW_RANGE(s, m, j, side) ((s)->range[j][side])
#else
#define TW_RANGE(s, m, j, side) tw_all((m)->dof_range[j][side])
#endif

/* Joint friction inside the range, a restoring spring-damper past a limit, at s's q and v;
 * root entries 0. */
static inline void tw_passive(const tn_model *m, const TW_STATE *s, tw *tau)
{
    int rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, j;
    const tw *q = s->q, *v = s->v;
    for (j = 0; j < rv; j++)
        tau[j] = tw_all(0.0);
    for (j = 0; j < m->ndof; j++) {
        tw qj = q[rq + j], qd = v[rv + j], t = -m->dof_damping[j] * qd;
        tw lo = TW_RANGE(s, m, j, 0), hi = TW_RANGE(s, m, j, 1);
        tw_mask below = TW_LT(qj, lo), above = TW_GT(qj, hi) & tw_not(below);
        /* each side computed only where some lane needs it (with one lane: a plain branch) */
        if (tw_any(below)) {
            tw t_lo = t + (m->dof_limit_stiffness[j] * (lo - qj) - m->dof_limit_damping[j] * qd);
            t = tw_sel(below, t_lo, t);
        }
        if (tw_any(above)) {
            tw t_hi = t + (m->dof_limit_stiffness[j] * (hi - qj) - m->dof_limit_damping[j] * qd);
            t = tw_sel(above, t_hi, t);
        }
        tau[rv + j] = t;
    }
}

/* PD torques of control c at time t toward targets with gains kp (a state's own: the genome's
 * part of the control), or the standing hold of the stance `stand` before the onset (c's, or
 * a lane's own: stand, onset); bounded by the torque limit.
 * Root entries 0. */
static inline void tw_control(const tn_model *m, const tn_control *c, const tw *q, const tw *v,
                              tw t, tw onset, const tw *stand, const tw *kp, const tw *target,
                              tw *tau)
{
    int rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, j;
    tw_mask react = TW_GE(t, onset);
    /* the reflex and the hold each computed only where some lane has it (one lane: one) */
    int reacting = tw_any(react), holding = tw_any(tw_not(react));
    for (j = 0; j < rv; j++)
        tau[j] = tw_all(0.0);
    for (j = 0; j < m->ndof; j++) {
        tw qj = q[rq + j], qd = v[rv + j], f, lim = tw_all(m->dof_torque_limit[j]);
        tw reflex = tw_all(0.0), hold = tw_all(0.0);
        if (reacting)
            reflex = kp[j] * (target[j] - qj) + c->kv[j] * (tw_all(c->target_vel[j]) - qd);
        if (holding)
            hold = c->stand_kp[j] * (stand[j] - qj) - c->stand_kv[j] * qd;
        f = tw_sel(react, reflex, hold);
        if (m->dof_torque_limit[j] > 0)
            f = tw_sel(TW_GT(f, lim), lim, tw_sel(TW_LT(f, -lim), -lim, f));
        tau[rv + j] = f;
    }
}

/* a force f at world point p on link l (where mask is set): into xfrc as force and torque
 * about the link origin */
TW_INLINE void tw_point_force(const tn_model *m, TW_STATE *s, int l, const tw p[3],
                              const tw f[3], tw_mask mask)
{
    const tw *origin = s->work.body[m->link_body[l]].p;
    tw d[3], t[3];
    d[0] = p[0] - origin[0];
    d[1] = p[1] - origin[1];
    d[2] = p[2] - origin[2];
    tw_cross(d, f, t);
    TW_ADD_WHERE(mask, s->xfrc[l][0], f[0]);
    TW_ADD_WHERE(mask, s->xfrc[l][1], f[1]);
    TW_ADD_WHERE(mask, s->xfrc[l][2], f[2]);
    TW_ADD_WHERE(mask, s->xfrc[l][3], t[0]);
    TW_ADD_WHERE(mask, s->xfrc[l][4], t[1]);
    TW_ADD_WHERE(mask, s->xfrc[l][5], t[2]);
}

/* Row i (world x, y or z) of box geometry g: its centre's coordinate i and its three half
 * edges' (axis[a][i], axis[a] along the box's axis a). */
TW_INLINE void tw_box_row(const tn_model *m, const TW_STATE *s, int g, int i, tw centre[3],
                          tw axis[3][3])
{
    int b = m->link_body[m->geom_link[g]], a;
    const tw *R = s->work.body[b].R + 3 * i, *origin = s->work.body[b].p;
    tw pos[3];
    tw_all3(m->geom_pos[g], pos);
    centre[i] = R[0] * pos[0] + R[1] * pos[1] + R[2] * pos[2] + origin[i];
    for (a = 0; a < 3; a++) {
        double h = 0.5 * m->geom_size[g][a];
        if (!m->geom_rotated[g]) {
            axis[a][i] = R[a] * h;
        } else { /* the box's axis a in the link frame, then in world */
            const double *Rg = m->geom_rot[g];
            tw u0 = tw_all(Rg[a] * h), u1 = tw_all(Rg[3 + a] * h), u2 = tw_all(Rg[6 + a] * h);
            axis[a][i] = R[0] * u0 + R[1] * u1 + R[2] * u2;
        }
    }
}

/* The height of box geometry g's lowest corner, from its world row z alone (tw_box_row: the
 * rows x and y follow only for a box near the floor). */
TW_INLINE tw tw_box_lowest(const tn_model *m, const TW_STATE *s, int g, tw centre[3],
                           tw axis[3][3])
{
    tw_box_row(m, s, g, 2, centre, axis);
    return centre[2] - tw_fabs(axis[0][2]) - tw_fabs(axis[1][2]) - tw_fabs(axis[2][2]);
}

/* The centre of round geometry g's sphere k in the link frame: a sphere's own centre, or the
 * end of a capsule's segment, k = 0 along its -z, 1 along +z. */
static inline void tw_round_centre(const tn_model *m, int g, int k, double c[3])
{
    const double *Rg = m->geom_rot[g];
    double half = m->geom_type[g] == TN_GEOM_CAPSULE ? (k ? 0.5 : -0.5) * m->geom_size[g][1] : 0;
    int a;
    for (a = 0; a < 3; a++)
        c[a] = m->geom_pos[g][a] + half * Rg[3 * a + 2];
}

/* Point k of geometry g in the link frame: a box's corner k (bit a picks the -/+ half edge
 * along its axis a), or the lowest point of a round geometry's sphere k. */
TW_INLINE void tw_point_local(const tn_model *m, const TW_STATE *s, int g, int k, tw local[3])
{
    int a;
    if (m->geom_type[g] == TN_GEOM_BOX && !m->geom_rotated[g]) {
        for (a = 0; a < 3; a++)
            local[a] = tw_all(m->geom_pos[g][a] + ((k >> a) & 1 ? 0.5 : -0.5) * m->geom_size[g][a]);
    } else if (m->geom_type[g] == TN_GEOM_BOX) { /* the corner along the box's own axes */
        const double *Rg = m->geom_rot[g];
        double u[3];
        for (a = 0; a < 3; a++)
            u[a] = ((k >> a) & 1 ? 0.5 : -0.5) * m->geom_size[g][a];
        for (a = 0; a < 3; a++)
            local[a] = tw_all(m->geom_pos[g][a] + (Rg[3 * a] * u[0] + Rg[3 * a + 1] * u[1] +
                                                    Rg[3 * a + 2] * u[2]));
    } else { /* the centre less the radius along the world's down, in link axes (R's row 2) */
        const tw *R = s->work.body[m->link_body[m->geom_link[g]]].R;
        double c[3], r = m->geom_size[g][0];
        tw_round_centre(m, g, k, c);
        for (a = 0; a < 3; a++)
            local[a] = c[a] - r * R[6 + a];
    }
}

/* Point k of round geometry g in world: the lowest point of its sphere k. */
TW_INLINE void tw_round_point(const tn_model *m, const TW_STATE *s, int g, int k, tw p[3])
{
    int b = m->link_body[m->geom_link[g]];
    const tw *R = s->work.body[b].R, *origin = s->work.body[b].p;
    double c[3];
    tw cw[3];
    tw_round_centre(m, g, k, c);
    tw_all3(c, cw);
    tw_mat_vec(R, cw, cw);
    p[0] = origin[0] + cw[0];
    p[1] = origin[1] + cw[1];
    p[2] = origin[2] + cw[2] - m->geom_size[g][0];
}

/* How far a round geometry's lowest point travels by rolling, per second of the step: its
 * sphere's centre moves w x (r z) faster than the material point under it. The friction
 * spring measures slip, so its anchor follows this (0 for a box, whose corners are material). */
TW_INLINE void tw_roll_rate(const tn_model *m, const TW_STATE *s, int g, tw roll[2])
{
    int b = m->link_body[m->geom_link[g]];
    const tw *R = s->work.body[b].R, *w = s->work.body[b].vel;
    tw ww[3];
    tw_mat_vec(R, w, ww); /* the link's angular velocity in world */
    roll[0] = m->geom_size[g][0] * ww[1];
    roll[1] = -m->geom_size[g][0] * ww[0];
}

/* The normal part of the floor force at point k (world p) of geometry g: the point's world
 * velocity v, its normal force fn and where it pushes (0 where it does not touch: v and fn
 * are then not computed, and the tangential part is 0). */
TW_INLINE void tw_floor_point_normal(const tn_model *m, const TW_STATE *s, int g, int k,
                                     const tw p[3], tw v[3], tw *fn, tw_mask *pushing)
{
    const tn_options *o = &m->opt;
    tw local[3], depth = o->floor_height - p[2];
    tw_mask touch = tw_not(TW_LE(depth, tw_all(0.0)));
    *pushing = touch;
    if (!tw_any(touch))
        return;
    tw_point_local(m, s, g, k, local);
    tw_link_point_velocity(m, s, m->geom_link[g], local, v);
    *fn = o->floor_stiffness * depth - o->floor_damping * v[2];
    *pushing = touch & tw_not(TW_LE(*fn, tw_all(0.0))); /* the floor never pulls */
}

/* The whole floor force f at point k (world p, velocity v, in slot) of geometry g from its
 * normal part (tw_floor_point_normal; some lane pushing) and its anchor state: Coulomb
 * friction, through the spring to the anchor where it sticks. */
TW_INLINE void tw_floor_point_friction(const tn_model *m, const TW_STATE *s, int g, int slot,
                                       const tw p[3], const tw v[3], tw fn, tw_mask pushing,
                                       tw f[3])
{
    const tn_options *o = &m->opt;
    tw fx, fy, ft, cap, slide[2], ax, ay;
    tw_mask stuck = s->contact_stuck[slot];
    ax = s->contact_anchor[slot][0];
    ay = s->contact_anchor[slot][1];
    if (m->geom_type[g] != TN_GEOM_BOX) { /* the anchor rolls along since the step began */
        tw roll[2], since = s->time - s->work.step_start;
        tw_roll_rate(m, s, g, roll);
        ax = ax + since * roll[0];
        ay = ay + since * roll[1];
    }
    /* stuck: the spring to the anchor, saturating at mu fn */
    fx = -o->floor_stiffness * (p[0] - ax) - o->floor_damping * v[0];
    fy = -o->floor_stiffness * (p[1] - ay) - o->floor_damping * v[1];
    slide[0] = slide[1] = tw_all(0.0);
    if (tw_any(pushing & stuck)) {
        tw_mask capped;
        tw ft2 = fx * fx + fy * fy;
        cap = o->floor_friction * fn;
        /* sqrt(ft2) > cap needs ft2 > cap^2 / (1 + 2^-53)^2, so no lane at or below
         * cap^2 (1 - 1e-12) (the product's rounding included) is capped: the square root
         * and the division are left out where every lane sticks well inside the cone */
        capped = TW_GT(ft2, cap * cap * (1.0 - 1e-12)) | TW_LT(cap, tw_all(0.0));
        if (tw_any(capped)) {
            ft = tw_sqrt(ft2);
            capped = TW_GT(ft, cap);
            if (tw_any(capped)) {
                fx = tw_sel(capped, fx * (cap / ft), fx);
                fy = tw_sel(capped, fy * (cap / ft), fy);
            }
        }
    }
    /* first touch: regularized Coulomb until the anchor is set (at the step's end) */
    if (tw_any(pushing & tw_not(stuck))) {
        tw vt = tw_sqrt(v[0] * v[0] + v[1] * v[1]), slip = tw_all(o->floor_slip);
        tw gain = o->floor_friction * fn / tw_sel(TW_GT(vt, slip), vt, slip);
        slide[0] = -gain * v[0];
        slide[1] = -gain * v[1];
    }
    f[0] = tw_sel(pushing, tw_sel(stuck, fx, slide[0]), tw_all(0.0));
    f[1] = tw_sel(pushing, tw_sel(stuck, fy, slide[1]), tw_all(0.0));
    f[2] = tw_sel(pushing, fn, tw_all(0.0));
}

/* A pushing point's force f (in slot, where mask `pushing`), recorded for the contact list,
 * added to its link's total and with `apply` into xfrc. */
TW_INLINE void tw_floor_point_add(const tn_model *m, TW_STATE *s, int g, int k, const tw p[3],
                                  const tw f[3], tw_mask pushing, tw *total, int apply)
{
    int i;
    tw_record_contact(m, s, g, k, p, f, pushing);
    for (i = 0; i < 3; i++)
        TW_ADD_WHERE(pushing, total[i], f[i]);
    if (apply)
        tw_point_force(m, s, m->geom_link[g], p, f, pushing);
}

/* what tw_contact does besides the floor forces: with TW_CONTACT_APPLY it adds them into xfrc;
 * with TW_CONTACT_KEEP (a state that has the scratch, TW_CONTACT_REUSE) it keeps the normal
 * part of every point that pushes, for tw_contact_again */
#define TW_CONTACT_APPLY 1
#define TW_CONTACT_KEEP 2

/* Point k of geometry g at world p (in slot): its floor force, recorded for the commit and the
 * contact list, added to its link's total, and as `mode` asks (TW_CONTACT_APPLY, _KEEP).
 * Returns whether it pushes (in some lane). */
TW_INLINE int tw_floor_point(const tn_model *m, TW_STATE *s, int g, int k, int slot,
                             const tw p[3], tw *total, int mode)
{
    tw f[3], v[3], fn;
    tw_mask pushing;
    tw_floor_point_normal(m, s, g, k, p, v, &fn, &pushing);
    if (!tw_any(pushing)) {
        s->work.point_fz[slot] = tw_all(0.0);
        return 0;
    }
#ifdef TW_CONTACT_REUSE
    if (mode & TW_CONTACT_KEEP) {
        int n = s->work.nkept++;
        s->work.kept[n][0] = g;
        s->work.kept[n][1] = k;
        s->work.kept_push[n] = pushing;
        memcpy(s->work.kept_vel[n], v, sizeof(tw) * 3);
        s->work.kept_fn[n] = fn;
    }
#endif
    tw_floor_point_friction(m, s, g, slot, p, v, fn, pushing, f);
    s->work.point_fz[slot] = f[2];
    tw_floor_point_add(m, s, g, k, p, f, pushing, total, mode & TW_CONTACT_APPLY);
    return 1;
}

/* Floor forces at every geometry point below the floor: the step's contacts (through
 * tw_record_contact, which the state's width defines), each point's position and normal force
 * in the scratch for tw_contact_commit, link_floor_force, and as `mode` asks (TW_CONTACT_APPLY:
 * into xfrc as well; TW_CONTACT_KEEP: the pushing points kept for tw_contact_again).
 * Returns the number of points pushing (with several lanes: of points pushing in some lane). */
static inline int tw_contact(const tn_model *m, TW_STATE *s, int mode)
{
    int l, g, k, a, i, touching = 0;
    tw_contact_list_clear(s);
#ifdef TW_CONTACT_REUSE
    s->work.nkept = 0;
#endif
    if (!m->opt.floor_enabled)
        return 0;
    for (l = 0; l < m->nlink; l++)
        for (i = 0; i < 3; i++)
            s->link_floor_force[l][i] = tw_all(0.0);
    for (g = 0; g < m->ngeom; g++) {
        tw centre[3], axis[3][3], *total = s->link_floor_force[m->geom_link[g]];
        int first = m->geom_point_adr[g];
        if (m->geom_type[g] != TN_GEOM_BOX) {
            for (k = 0; k < m->geom_point_num[g]; k++) {
                tw *p = s->work.point_pos[first + k];
                tw_round_point(m, s, g, k, p);
                touching += tw_floor_point(m, s, g, k, first + k, p, total, mode);
            }
            continue;
        }
        if (!tw_any(tw_not(TW_GE(tw_box_lowest(m, s, g, centre, axis),
                                 tw_all(m->opt.floor_height))))) {
            for (k = 0; k < TN_BOX_CORNERS; k++) /* no corner of it near the floor */
                s->work.point_fz[first + k] = tw_all(0.0);
            continue;
        }
        tw_box_row(m, s, g, 0, centre, axis);
        tw_box_row(m, s, g, 1, centre, axis);
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            /* corner k: bit a picks the -/+ half edge along the box's axis a (p + x, p - x:
             * what p + (+-1 * x) rounds to); its height first, and its x, y only where it
             * touches in some lane -- elsewhere its floor force is 0, and the anchor update
             * (tw_contact_commit) does not keep what it computes from the point */
            tw *p = s->work.point_pos[first + k];
            p[2] = centre[2];
            for (a = 0; a < 3; a++)
                p[2] = (k >> a) & 1 ? p[2] + axis[a][2] : p[2] - axis[a][2];
            if (!tw_any(tw_not(TW_LE(m->opt.floor_height - p[2], tw_all(0.0))))) {
                s->work.point_fz[first + k] = tw_all(0.0);
                continue;
            }
            p[0] = centre[0];
            p[1] = centre[1];
            for (a = 0; a < 3; a++)
                if ((k >> a) & 1) {
                    p[0] += axis[a][0];
                    p[1] += axis[a][1];
                } else {
                    p[0] -= axis[a][0];
                    p[1] -= axis[a][1];
                }
            touching += tw_floor_point(m, s, g, k, first + k, p, total, mode);
        }
    }
#ifdef TW_CONTACT_REUSE
    s->work.contact_current = (mode & TW_CONTACT_KEEP) != 0; /* until the kinematics change */
#endif
    return touching;
}

#ifdef TW_CONTACT_REUSE
/* tw_contact again at the state of the last one, which kept its points (TW_CONTACT_KEEP), the
 * anchors moved since (tw_contact_commit): a pushing point's position, velocity and normal
 * force are the ones that contact computed, by the same operations on the same numbers, so
 * only the friction is computed anew, and the result is tw_contact's to the bit. */
static inline int tw_contact_again(const tn_model *m, TW_STATE *s, int mode)
{
    int l, n, i;
    tw_contact_list_clear(s);
    if (!m->opt.floor_enabled)
        return 0;
    for (l = 0; l < m->nlink; l++)
        for (i = 0; i < 3; i++)
            s->link_floor_force[l][i] = tw_all(0.0);
    for (n = 0; n < s->work.nkept; n++) { /* in tw_contact's order */
        int g = s->work.kept[n][0], k = s->work.kept[n][1], slot = m->geom_point_adr[g] + k;
        const tw *p = s->work.point_pos[slot];
        tw f[3];
        tw_floor_point_friction(m, s, g, slot, p, s->work.kept_vel[n], s->work.kept_fn[n],
                                s->work.kept_push[n], f);
        s->work.point_fz[slot] = f[2];
        tw_floor_point_add(m, s, g, k, p, f, s->work.kept_push[n],
                           s->link_floor_force[m->geom_link[g]], mode & TW_CONTACT_APPLY);
    }
    return s->work.nkept;
}
#endif

/* Moves the friction anchors after a completed step, from the floor forces at its end (the
 * scratch of the last tw_contact). */
static inline void tw_contact_commit(const tn_model *m, TW_STATE *s)
{
    const tn_options *o = &m->opt;
    int g, k;
    if (!o->floor_enabled)
        return;
    for (g = 0; g < m->ngeom; g++)
        for (k = 0; k < m->geom_point_num[g]; k++) {
            int slot = m->geom_point_adr[g] + k;
            const tw *p = s->work.point_pos[slot];
            tw fz = s->work.point_fz[slot], *a = s->contact_anchor[slot], dx, dy, d, cap;
            tw_mask off = TW_LE(fz, tw_all(0.0)), was = s->contact_stuck[slot], move;
            if (!tw_any(tw_not(off) | was))
                continue;
            if (m->geom_type[g] != TN_GEOM_BOX) { /* the step's rolling: see tw_roll_rate */
                tw roll[2], since = s->time - s->work.step_start;
                tw_roll_rate(m, s, g, roll);
                a[0] = tw_sel(tw_not(off) & was, a[0] + since * roll[0], a[0]);
                a[1] = tw_sel(tw_not(off) & was, a[1] + since * roll[1], a[1]);
            }
            dx = p[0] - a[0];
            dy = p[1] - a[1];
            d = tw_sqrt(dx * dx + dy * dy);
            cap = o->floor_friction * fz / o->floor_stiffness;
            move = tw_not(off) & was & TW_GT(d, cap);
            /* lifted off: the next touch starts afresh; a new touch anchors where it is; a
             * sliding one drags its anchor so that the spring alone carries mu fn */
            a[0] = tw_sel(tw_not(off) & tw_not(was), p[0], tw_sel(move, p[0] - dx * cap / d, a[0]));
            a[1] = tw_sel(tw_not(off) & tw_not(was), p[1], tw_sel(move, p[1] - dy * cap / d, a[1]));
            s->contact_stuck[slot] = tw_not(off);
        }
}

/* Push p (input entry i) as evaluated at step size h: the window [from, until) its step's
 * start must lie in, its point (link frame) and force. A state may carry each lane's own
 * pushes, onset and stance (the lanes' state, lib/sim/lanes_run.h, defines TW_LANE_INPUT): the
 * input's pushes then give only their links. */
TW_INLINE void tw_push_of(const TW_STATE *s, int i, const tn_push *p, double h, tw *from,
                          tw *until, tw point[3], tw force[3])
{
#ifdef TW_LANE_INPUT
    (void)p;
    (void)h;
    *from = s->push_from[i];
    *until = s->push_until[i];
    memcpy(point, s->push_point[i], sizeof(tw) * 3);
    memcpy(force, s->push_force[i], sizeof(tw) * 3);
#else
    (void)s;
    (void)i;
    *from = tw_all(p->start - 0.5 * h);
    *until = tw_all(p->start + p->duration - 0.5 * h);
    tw_all3(p->point, point);
    tw_all3(p->force, force);
#endif
}

#ifdef TW_LANE_INPUT
#define TW_ONSET(s, c) ((s)->onset)
#define TW_STAND(s, c) ((s)->stand_target)
#else
#define TW_ONSET(s, c) tw_all((c)->onset)
#define TW_STAND(s, c) ((c)->stand_target)
#endif

/* Every force of one evaluation into s->qfrc and s->xfrc, for input in (may be NULL) with the
 * control's gains kp and targets given apart (a lane's own). Returns 0 when no link force was
 * applied (xfrc is then all zero). */
static inline int tw_forces(const tn_model *m, const tn_input *in, TW_STATE *s, const tw *kp,
                            const tw *target)
{
    int i, j, nv = m->nv, linked;
    for (i = 0; i < m->nlink; i++)
        for (j = 0; j < 6; j++)
            s->xfrc[i][j] = tw_all(0.0);
    tw_passive(m, s, s->qfrc_passive);
    for (i = 0; i < nv; i++)
        s->qfrc[i] = s->qfrc_passive[i];
#ifdef TW_CONTACT_REUSE
    linked = (s->work.contact_current ? tw_contact_again(m, s, TW_CONTACT_APPLY)
                                      : tw_contact(m, s, TW_CONTACT_APPLY)) > 0;
#else
    linked = tw_contact(m, s, TW_CONTACT_APPLY) > 0;
#endif
    if (!in)
        return linked;
    for (i = 0; i < nv; i++)
        s->qfrc[i] += in->tau[i];
    for (i = 0; i < in->nforce && i < TN_MAX_LINK_FORCES; i++) {
        const tn_link_force *lf = &in->force[i];
        tw p[3], f[3];
        if (lf->link < 0 || lf->link >= m->nlink)
            continue;
        tw_all3(lf->point, p);
        tw_all3(lf->force, f);
        tw_point_force(m, s, lf->link, p, f, tw_not(TW_NONE));
        linked = 1;
    }
    for (i = 0; i < in->npush && i < TN_MAX_PUSHES; i++) {
        /* on or off for a whole step, by its start time, with a half-step tolerance so that
         * float rounding of the clock cannot drop a step */
        const tn_push *p = &in->push[i];
        double h = m->opt.timestep;
        tw t = s->work.step_start, w[3], f[3], from, until;
        const tw *R, *origin;
        tw_mask on;
        if (p->link < 0 || p->link >= m->nlink)
            continue;
        tw_push_of(s, i, p, h, &from, &until, w, f);
        on = tw_not(TW_LT(t, from) | TW_GE(t, until));
        if (!tw_any(on))
            continue;
        R = s->work.body[m->link_body[p->link]].R;
        origin = s->work.body[m->link_body[p->link]].p;
        tw_mat_vec(R, w, w);
        w[0] = origin[0] + w[0];
        w[1] = origin[1] + w[1];
        w[2] = origin[2] + w[2];
        tw_point_force(m, s, p->link, w, f, on);
        linked = 1;
    }
    if (in->control) {
        tw_control(m, in->control, s->q, s->v, s->time, TW_ONSET(s, in->control),
                   TW_STAND(s, in->control), kp, target, s->qfrc_control);
        for (i = 0; i < nv; i++)
            s->qfrc[i] += s->qfrc_control[i];
    }
    return linked;
}

#endif
