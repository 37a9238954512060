/* The start of an episode: the range table's stance, balanced over the feet, on the floor. */
#include "tentou/scenario.h"
#include "engine/internal.h"
#include "engine/spatial.h"
#include "sim.h"

/* Residuals of the stance for root pitch p and balance angle a: the feet level, and the centre
 * of mass com_ahead in front of the ankles. */
static void stance_residual(const tn_scenario *sc, tn_state *s, double p, double a, double r[2])
{
    const tn_model *m = &sc->model;
    double com[3], mid = 0.0;
    int i, rq = 7;
    s->q[3] = cos(0.5 * p); s->q[4] = 0.0; s->q[5] = sin(0.5 * p); s->q[6] = 0.0;
    for (i = 0; i < 2; i++)
        if (sc->balance_dofs[i] >= 0)
            s->q[rq + sc->balance_dofs[i]] = a;
    tn_kinematics(m, s);
    tn_com(m, s, com);
    r[0] = 0.0;
    for (i = 0; i < 2; i++) {
        int f = sc->feet[i];
        mid += 0.5 * s->link_pos[f][0]; /* the ankle: the foot link's origin */
        r[0] += 0.5 * s->link_rot[f][6]; /* z of the foot's x axis: zero when level */
    }
    r[1] = com[0] - (mid + sc->com_ahead);
}

/* Newton's method on the two residuals, from the range table's start angles */
static tn_status balance(tn_scenario *sc, tn_state *s, tn_error *err)
{
    const tn_model *m = &sc->model;
    double p = 0.0, a = sc->balance_dofs[0] >= 0 ? m->dof_start[sc->balance_dofs[0]] : 0.0;
    double r[2], rp[2], ra[2], eps = 1e-7;
    int it, j = sc->balance_dofs[0];
    for (it = 0; it < 50; it++) {
        double J[4], det, dp, da;
        stance_residual(sc, s, p, a, r);
        if (fabs(r[0]) < 1e-12 && fabs(r[1]) < 1e-12)
            break;
        stance_residual(sc, s, p + eps, a, rp);
        stance_residual(sc, s, p, a + eps, ra);
        J[0] = (rp[0] - r[0]) / eps; J[1] = (ra[0] - r[0]) / eps;
        J[2] = (rp[1] - r[1]) / eps; J[3] = (ra[1] - r[1]) / eps;
        det = J[0] * J[3] - J[1] * J[2];
        if (fabs(det) < 1e-12)
            return tn_error_set(err, TN_ERR_MODEL, sc->path, 0, 0,
                                "cannot balance the stance: the balance DOFs do not move the "
                                "centre of mass over the feet");
        dp = (J[3] * r[0] - J[1] * r[1]) / det;
        da = (-J[2] * r[0] + J[0] * r[1]) / det;
        p -= dp;
        a -= da;
    }
    stance_residual(sc, s, p, a, r);
    if (fabs(r[0]) > 1e-9 || fabs(r[1]) > 1e-9)
        return tn_error_set(err, TN_ERR_MODEL, sc->path, 0, 0,
                            "cannot balance the stance over the feet");
    if (j >= 0 && (a < m->dof_range[j][0] || a > m->dof_range[j][1]))
        return tn_error_set(err, TN_ERR_MODEL, sc->path, 0, 0,
                            "balancing the stance needs %s = %.1f deg, outside its range "
                            "[%.1f, %.1f] deg", m->dof_name[j], a * 180 / TNI_PI,
                            m->dof_range[j][0] * 180 / TNI_PI, m->dof_range[j][1] * 180 / TNI_PI);
    for (it = 0; it < 2; it++)
        if (sc->balance_dofs[it] >= 0)
            sc->start_dof[sc->balance_dofs[it]] = a;
    sc->start_pitch = p;
    return TN_OK;
}

tn_status tni_stance_balance(tn_scenario *sc, tn_error *err)
{
    tn_state *s;
    tn_status st;
    memcpy(sc->start_dof, sc->model.dof_start, sizeof sc->start_dof);
    sc->start_pitch = 0.0;
    if (!sc->model.floating || sc->feet[0] < 0 || sc->feet[1] < 0)
        return TN_OK;
    s = tn_state_new(&sc->model);
    if (!s)
        return tn_error_set(err, TN_ERR_NOMEM, sc->path, 0, 0, "out of memory");
    st = balance(sc, s, err);
    tn_state_free(s);
    return st;
}

void tni_stance_pose(const tn_scenario *sc, tn_state *s)
{
    const tn_model *m = &sc->model;
    tn_state_reset(m, s);
    memcpy(s->q + 7 * m->floating, sc->start_dof, sizeof(double) * (size_t)m->ndof);
    if (m->floating) {
        s->q[3] = cos(0.5 * sc->start_pitch);
        s->q[5] = sin(0.5 * sc->start_pitch);
    }
    tn_kinematics(m, s);
    if (!m->floating)
        return;
    if (sc->feet[0] >= 0 && sc->feet[1] >= 0) {
        /* centre the feet on the origin */
        double b0[3], b1[3], c0[3], c1[3], size[3];
        tn_model_link_bounds(m, sc->feet[0], b0, size);
        tn_model_link_bounds(m, sc->feet[1], b1, size);
        tn_point_world(m, s, sc->feet[0], b0, c0);
        tn_point_world(m, s, sc->feet[1], b1, c1);
        s->q[0] -= 0.5 * (c0[0] + c1[0]);
        s->q[1] -= 0.5 * (c0[1] + c1[1]);
        tn_kinematics(m, s);
    }
    if (m->opt.floor_enabled && m->ngeom > 0) {
        s->q[2] += m->opt.floor_height - tni_lowest_point(m, s);
        tn_kinematics(m, s);
    }
}

tn_status tni_stance_settle(tn_scenario *sc, tn_error *err)
{
    const tn_model *m = &sc->model;
    tn_control hold = sc->control;
    tn_input in;
    tn_state *s;
    int i;
    sc->settled = 0;
    if (!m->floating || !m->opt.floor_enabled)
        return TN_OK;
    s = tn_state_new(m);
    if (!s)
        return tn_error_set(err, TN_ERR_NOMEM, sc->path, 0, 0, "out of memory");
    tni_stance_pose(sc, s);
    hold.onset = 1e300; /* standing gains only */
    tn_input_clear(&in);
    in.control = &hold;
    /* kinetic damping (dynamic relaxation): step freely, and stop every motion each time the
     * kinetic energy passes a peak, until there is no energy left to release */
    {
        double prev = 0.0, ke = 0.0;
        for (i = 0; i < 20000; i++) {
            if (tn_step(m, &in, s) != TN_OK) {
                tn_state_free(s);
                return tn_error_set(err, TN_ERR_NONFINITE, sc->path, 0, 0,
                                    "the stance does not settle on the floor (non-finite state)");
            }
            tn_energy(m, s, &ke, NULL);
            if (i > 100 && ke < 1e-12)
                break;
            if (ke < prev) {
                memset(s->v, 0, sizeof(double) * (size_t)m->nv);
                ke = 0.0;
            }
            prev = ke;
        }
    }
    memcpy(sc->start_q, s->q, sizeof sc->start_q);
    memcpy(sc->start_anchor, s->contact_anchor, sizeof sc->start_anchor);
    memcpy(sc->start_stuck, s->contact_stuck, sizeof sc->start_stuck);
    sc->settled = 1;
    tn_state_free(s);
    return TN_OK;
}

tn_status tn_scenario_start(const tn_scenario *sc, tn_state *s, tn_error *err)
{
    const tn_model *m = &sc->model;
    (void)err;
    if (!sc->settled) {
        tni_stance_pose(sc, s);
        return TN_OK;
    }
    tn_state_reset(m, s);
    memcpy(s->q, sc->start_q, sizeof s->q);
    memcpy(s->contact_anchor, sc->start_anchor, sizeof s->contact_anchor);
    memcpy(s->contact_stuck, sc->start_stuck, sizeof s->contact_stuck);
    tn_kinematics(m, s);
    tn_contact_forces(m, s);
    return TN_OK;
}
