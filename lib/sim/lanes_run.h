/* The falling fitness's episode (episode.c, fitness.c) on TNI_W lanes: TNI_W genomes' falls
 * stepped side by side, one per SIMD lane, each lane refilled with the next genome as soon as
 * its episode ends. Included by lanes4.c and lanes8.c, one width each.
 *
 * The step is that of the one-by-one path, the same lines (lib/engine/stage_*.h) compiled for
 * vectors of TNI_W doubles; the state is structure-of-arrays with the field names of
 * tn_state, every number a vector of TNI_W lanes. So a lane's damage is bit-identical to
 * tn_episode_run's for the same genome, whatever its neighbours (test/test_lanes.c). */
#ifndef TENTOU_LANES_RUN_H
#define TENTOU_LANES_RUN_H

#include "engine/width.h"

typedef struct tnl_state {
    tw time;
    tw q[TN_MAX_NQ], v[TN_MAX_NV], qacc[TN_MAX_NV], qfrc[TN_MAX_NV];
    tw xfrc[TN_MAX_LINKS][6];
    tw contact_anchor[TN_MAX_LINKS][TN_BOX_CORNERS][2];
    tw_mask contact_stuck[TN_MAX_LINKS][TN_BOX_CORNERS];
    tw contact_pos[TN_MAX_LINKS][TN_BOX_CORNERS][3];
    tw contact_force[TN_MAX_LINKS][TN_BOX_CORNERS][3];
    tw link_floor_force[TN_MAX_LINKS][3];
    tw qfrc_passive[TN_MAX_NV], qfrc_control[TN_MAX_NV];
    struct {
        tw cs[TN_MAX_BODIES][2], r[TN_MAX_BODIES][3], R[TN_MAX_BODIES][9], p[TN_MAX_BODIES][3];
        tw vel[TN_MAX_BODIES][6], c[TN_MAX_BODIES][6];
        tw IA[TN_MAX_BODIES][21], pA[TN_MAX_BODIES][6], U[TN_MAX_BODIES][6];
        tw D[TN_MAX_BODIES], u[TN_MAX_BODIES], acc[TN_MAX_BODIES][6], fext[TN_MAX_BODIES][6];
        tw kq[TN_MAX_NQ], sq[TN_MAX_NQ], sv[TN_MAX_NV], q0[TN_MAX_NQ], v0[TN_MAX_NV];
        tw step_start;
    } work;
    /* the genome's part of the control, the rest of the input as the one-by-one episode's */
    tw kp[TN_MAX_DOFS], target[TN_MAX_DOFS];
    tn_control control;
    tn_input in;
    /* the episode of each lane */
    tw peak[TN_MAX_LINKS], still;
    long steps[TNI_W];
    int ticket[TNI_W]; /* -1: idle */
} tnl_state;

#define TW_STATE tnl_state
#include "engine/stage_step.h"

/* One RK4 step (tn_step); the kinematics of s->q, s->v are current. Returns the lanes whose
 * q and v stayed finite; the end state's kinematics and floor forces are then current and the
 * anchors moved. */
static tw_mask lanes_step(const tn_model *m, tnl_state *s)
{
    tw_mask finite = tw_not(TW_NONE);
    int i;
    s->work.step_start = s->time;
    memcpy(s->work.q0, s->q, sizeof(tw) * (size_t)m->nq);
    memcpy(s->work.v0, s->v, sizeof(tw) * (size_t)m->nv);
    tw_rk4(m, &s->in, s, s->kp, s->target);
    for (i = 0; i < m->nq; i++)
        finite &= TW_EQ(s->q[i] - s->q[i], tw_all(0.0));
    for (i = 0; i < m->nv; i++)
        finite &= TW_EQ(s->v[i] - s->v[i], tw_all(0.0));
    s->time = s->time + m->opt.timestep;
    tw_kinematics_bodies(m, s);
    tw_contact(m, s, 0);
    tw_contact_commit(m, s);
    return finite;
}

/* lane `lane` at the scenario's settled start, with the genome's kp and targets */
static void lanes_load(const tn_scenario *sc, tnl_state *s, int lane, const double *genes)
{
    const tn_model *m = &sc->model;
    int i, l, k;
    for (i = 0; i < m->nq; i++)
        s->q[i][lane] = sc->start_q[i];
    for (i = 0; i < m->nv; i++)
        s->v[i][lane] = 0.0;
    for (i = 0; i < m->ndof; i++) {
        s->kp[i][lane] = genes[i];
        s->target[i][lane] = genes[m->ndof + i];
    }
    for (l = 0; l < m->nlink; l++) {
        for (k = 0; k < TN_BOX_CORNERS; k++) {
            s->contact_anchor[l][k][0][lane] = sc->start_anchor[l][k][0];
            s->contact_anchor[l][k][1][lane] = sc->start_anchor[l][k][1];
            s->contact_stuck[l][k][lane] = sc->start_stuck[l][k] ? -1 : 0;
        }
        s->peak[l][lane] = 0.0;
    }
    s->time[lane] = 0.0;
    s->still[lane] = 0.0;
    s->steps[lane] = 0;
}

/* the next genome into lane, or the lane idle (at the start pose) when there is none */
static void lanes_refill(const tn_scenario *sc, tnl_state *s, const tnl_source *src, int lane,
                         double *genes)
{
    s->ticket[lane] = src->take(src->user, genes);
    lanes_load(sc, s, lane, genes);
}

static double lanes_damage(const tn_model *m, const tnl_state *s, int lane)
{
    double d = 0.0;
    int l;
    for (l = 0; l < m->nlink; l++)
        d += m->link_damage_weight[l] * s->peak[l][lane];
    return d;
}

/* Runs the episode of every genome src gives, TNI_W at a time. */
static void lanes_run(const tn_scenario *sc, tnl_state *s, const tnl_source *src)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep, quiet_from = tni_quiet_from(sc, sc->control.onset);
    double genes[2 * TN_MAX_DOFS] = {0};
    long nstep = (long)(sc->duration / h + 0.5);
    int lane, l, j, active;
    /* the input of the one-by-one episode (tn_episode_run): no torques or point forces, the
     * scenario's pushes, its control with zero target velocities (tn_fitness_control) */
    tn_input_clear(&s->in);
    s->in.npush = sc->npush;
    memcpy(s->in.push, sc->push, sizeof s->in.push);
    s->control = sc->control;
    for (j = 0; j < m->ndof; j++)
        s->control.target_vel[j] = 0.0;
    s->in.control = &s->control;
    for (lane = 0, active = 0; lane < TNI_W; lane++) {
        lanes_refill(sc, s, src, lane, genes);
        active += s->ticket[lane] >= 0;
    }
    if (nstep < 1) { /* no step: nothing can touch, D = 0 */
        for (lane = 0; lane < TNI_W; lane++)
            for (; s->ticket[lane] >= 0; lanes_refill(sc, s, src, lane, genes))
                src->put(src->user, s->ticket[lane], 0.0);
        return;
    }
    tw_kinematics_bodies(m, s);
    while (active > 0) {
        tw_mask finite = lanes_step(m, s), rest = TW_NONE;
        int reloaded = 0;
        for (l = 0; l < m->nlink; l++) {
            tw fz = s->link_floor_force[l][2];
            s->peak[l] = tw_sel(TW_GT(fz, s->peak[l]), fz, s->peak[l]);
        }
        /* at rest: every link slow for rest_time, once the pushes and the reaction began */
        if (sc->rest_time > 0) {
            tw speed = tw_max_link_speed(m, s);
            tw still = tw_sel(TW_LT(speed, tw_all(sc->rest_speed)), s->still + h, tw_all(0.0));
            s->still = tw_sel(TW_GT(s->time, tw_all(quiet_from)), still, s->still);
            rest = TW_GE(s->still, tw_all(sc->rest_time));
        }
        for (lane = 0; lane < TNI_W; lane++) {
            if (s->ticket[lane] < 0)
                continue;
            if (!finite[lane])
                src->put(src->user, s->ticket[lane], INFINITY);
            else if (++s->steps[lane] >= nstep || rest[lane])
                src->put(src->user, s->ticket[lane], lanes_damage(m, s, lane));
            else
                continue;
            lanes_refill(sc, s, src, lane, genes);
            active -= s->ticket[lane] < 0;
            reloaded = 1;
        }
        if (reloaded)
            tw_kinematics_bodies(m, s);
    }
}

#endif
