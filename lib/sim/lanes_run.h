/* The falling fitness's episode (episode.c, fitness.c) on TNI_W lanes: TNI_W genomes' falls
 * stepped side by side, one per SIMD lane, each lane refilled with the next genome as soon as
 * its episode ends. Included by lanes4.c and lanes8.c, one width each.
 *
 * The step is that of the one-by-one path, the same lines (lib/engine/stage_*.h) compiled for
 * vectors of TNI_W doubles; the state is structure-of-arrays with the field names of
 * tn_state, every number a vector of TNI_W lanes. So a lane's damage is bit-identical to
 * tn_episode_run's for the same genome, whatever its neighbours (test/test_lanes.c).
 *
 * A lane may have its own pushes and onset, and its state watched after every step
 * (tnl_watch, lanes.h): the sweep's falls of one body run so (lib/study/piece.c).
 *
 * Once the genomes run out, the few episodes still running may go on in a narrower width
 * (tnl_handoff: the 8 lanes hand 4 or fewer to the 4, lanes.c): each leaves as lanes_save
 * writes it and goes on from lanes_resume, to the same bits. A new episode enters a lane the
 * same way, from its start as lanes_fresh writes it. */
#ifndef TENTOU_LANES_RUN_H
#define TENTOU_LANES_RUN_H

#include "engine/spatial.h"
#include "engine/width.h"

typedef struct tnl_state {
    tw time;
    tw q[TN_MAX_NQ], v[TN_MAX_NV], qacc[TN_MAX_NV], qfrc[TN_MAX_NV];
    tw xfrc[TN_MAX_LINKS][6];
    tw contact_anchor[TN_MAX_CONTACT_POINTS][2];
    tw_mask contact_stuck[TN_MAX_CONTACT_POINTS];
    tw link_floor_force[TN_MAX_LINKS][3];
    tw qfrc_passive[TN_MAX_NV], qfrc_control[TN_MAX_NV];
    struct {
        struct { /* a body's numbers together, as tn_state's */
            tw IA[21], pA[6], U[6], D, u, c[6], cs[2], r[3], acc[6], vel[6], R[9], p[3];
            tw fext[6];
        } body[TN_MAX_BODIES];
        tw kq[TN_MAX_NQ], sq[TN_MAX_NQ], sv[TN_MAX_NV], q0[TN_MAX_NQ], v0[TN_MAX_NV];
        tw step_start;
        tw point_pos[TN_MAX_CONTACT_POINTS][3], point_fz[TN_MAX_CONTACT_POINTS];
        /* the normal part of each point pushing at the step's end (geometry, corner; where
         * it pushes, velocity, normal force), current while contact_current: the next step's
         * first evaluation is at that state (stage_forces.h's tw_contact_again) */
        int kept[TN_MAX_CONTACT_POINTS][2], nkept, contact_current;
        tw_mask kept_push[TN_MAX_CONTACT_POINTS];
        tw kept_vel[TN_MAX_CONTACT_POINTS][3], kept_fn[TN_MAX_CONTACT_POINTS];
    } work;
    /* the genome's part of the control, the rest of the input as the one-by-one episode's */
    tw kp[TN_MAX_DOFS], target[TN_MAX_DOFS];
    /* each lane's movable ranges: stage_forces.h's TW_LANE_RANGES */
    tw range[TN_MAX_DOFS][2];
    tn_control control;
    tn_input in;
    /* each lane's pushes (on in.push's links), onset and stance held before it:
     * stage_forces.h's TW_LANE_INPUT */
    tw push_from[TN_MAX_PUSHES], push_until[TN_MAX_PUSHES];
    tw push_point[TN_MAX_PUSHES][3], push_force[TN_MAX_PUSHES][3];
    tw onset, quiet_from, stand_target[TN_MAX_DOFS];
    /* the episode of each lane */
    tw peak[TN_MAX_LINKS], still;
    long steps[TNI_W];
    int ticket[TNI_W]; /* -1: idle */
    tn_state view;     /* one lane's state as a watch sees it */
} tnl_state;

#define TW_STATE tnl_state
#define TW_LANE_INPUT 1
#define TW_LANE_RANGES 1
#define TW_CONTACT_REUSE 1 /* stage_forces.h's tw_contact_again */
/* the lanes keep no contact list: the episode needs only the links' floor forces */
static inline void tw_contact_list_clear(tnl_state *s)
{
    (void)s;
}
static inline void tw_record_contact(const tn_model *m, tnl_state *s, int g, int k,
                                     const tw p[3], const tw f[3], tw_mask pushing)
{
    (void)m; (void)s; (void)g; (void)k; (void)p; (void)f; (void)pushing;
}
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
    tw_contact(m, s, TW_CONTACT_KEEP);
    tw_contact_commit(m, s);
    return finite;
}

/* The episode of genome `genes` (ticket) at its start, as lanes_save would give it: the
 * settled start, stance and movable ranges of the ticket's scenario (the source's, or sc),
 * the genome's kp and targets, the scenario's pushes and onset or the watch's for the ticket. */
static void lanes_fresh(const tn_scenario *sc, const tnl_state *s, const tnl_source *src,
                        int ticket, const double *genes, tnl_lane *out)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep, onset = s->control.onset;
    tn_push push[TN_MAX_PUSHES];
    int i, k;
    if (src->scenario && ticket >= 0)
        sc = src->scenario(src->user, ticket);
    memcpy(push, sc->push, sizeof push);
    if (src->watch && src->watch->input && ticket >= 0)
        src->watch->input(src->user, ticket, push, &onset);
    out->ticket = ticket;
    out->steps = 0;
    out->time = 0.0;
    out->still = 0.0;
    out->onset = onset;
    out->quiet_from = tni_quiet_from(push, sc->npush, onset);
    memcpy(out->q, sc->start_q, sizeof(double) * (size_t)m->nq);
    memset(out->v, 0, sizeof(double) * (size_t)m->nv);
    for (k = 0; k < m->npoint; k++) {
        out->anchor[k][0] = sc->start_anchor[k][0];
        out->anchor[k][1] = sc->start_anchor[k][1];
        out->stuck[k] = sc->start_stuck[k] != 0;
    }
    memset(out->floor_force, 0, sizeof(double) * 3 * (size_t)m->nlink);
    memset(out->peak, 0, sizeof(double) * (size_t)m->nlink);
    memcpy(out->kp, genes, sizeof(double) * (size_t)m->ndof);
    memcpy(out->target, genes + m->ndof, sizeof(double) * (size_t)m->ndof);
    memcpy(out->range, sc->model.dof_range, sizeof(double) * 2 * (size_t)m->ndof);
    memcpy(out->stand, sc->control.stand_target, sizeof(double) * (size_t)m->ndof);
    for (i = 0; i < sc->npush; i++) { /* as tw_push_of computes them for one state */
        const tn_push *p = &push[i];
        out->push_from[i] = p->start - 0.5 * h;
        out->push_until[i] = p->start + p->duration - 0.5 * h;
        for (k = 0; k < 3; k++) {
            out->push_point[i][k] = p->point[k];
            out->push_force[i][k] = p->force[k];
        }
    }
}

/* lane's episode in flight into out (tnl_lane), to go on in another width */
static void lanes_save(const tn_scenario *sc, const tnl_state *s, int lane, tnl_lane *out)
{
    const tn_model *m = &sc->model;
    int i, k;
    out->ticket = s->ticket[lane];
    out->steps = s->steps[lane];
    out->time = s->time[lane];
    out->still = s->still[lane];
    out->onset = s->onset[lane];
    out->quiet_from = s->quiet_from[lane];
    for (i = 0; i < m->nq; i++)
        out->q[i] = s->q[i][lane];
    for (i = 0; i < m->nv; i++)
        out->v[i] = s->v[i][lane];
    for (k = 0; k < m->npoint; k++) {
        out->anchor[k][0] = s->contact_anchor[k][0][lane];
        out->anchor[k][1] = s->contact_anchor[k][1][lane];
        out->stuck[k] = s->contact_stuck[k][lane] != 0;
    }
    for (i = 0; i < m->nlink; i++) {
        for (k = 0; k < 3; k++)
            out->floor_force[i][k] = s->link_floor_force[i][k][lane];
        out->peak[i] = s->peak[i][lane];
    }
    for (i = 0; i < m->ndof; i++) {
        out->kp[i] = s->kp[i][lane];
        out->target[i] = s->target[i][lane];
        out->range[i][0] = s->range[i][0][lane];
        out->range[i][1] = s->range[i][1][lane];
        out->stand[i] = s->stand_target[i][lane];
    }
    for (i = 0; i < sc->npush; i++) {
        out->push_from[i] = s->push_from[i][lane];
        out->push_until[i] = s->push_until[i][lane];
        for (k = 0; k < 3; k++) {
            out->push_point[i][k] = s->push_point[i][k][lane];
            out->push_force[i][k] = s->push_force[i][k][lane];
        }
    }
}

/* lane goes on with the episode in (lanes_save, lanes_fresh); its kinematics are to be made
 * current */
static void lanes_resume(const tn_scenario *sc, tnl_state *s, int lane, const tnl_lane *in)
{
    const tn_model *m = &sc->model;
    int i, k;
    s->ticket[lane] = in->ticket;
    s->steps[lane] = in->steps;
    s->time[lane] = in->time;
    s->still[lane] = in->still;
    s->onset[lane] = in->onset;
    s->quiet_from[lane] = in->quiet_from;
    for (i = 0; i < m->nq; i++)
        s->q[i][lane] = in->q[i];
    for (i = 0; i < m->nv; i++)
        s->v[i][lane] = in->v[i];
    for (k = 0; k < m->npoint; k++) {
        s->contact_anchor[k][0][lane] = in->anchor[k][0];
        s->contact_anchor[k][1][lane] = in->anchor[k][1];
        s->contact_stuck[k][lane] = in->stuck[k] ? -1 : 0;
    }
    for (i = 0; i < m->nlink; i++) {
        for (k = 0; k < 3; k++)
            s->link_floor_force[i][k][lane] = in->floor_force[i][k];
        s->peak[i][lane] = in->peak[i];
    }
    for (i = 0; i < m->ndof; i++) {
        s->kp[i][lane] = in->kp[i];
        s->target[i][lane] = in->target[i];
        s->range[i][0][lane] = in->range[i][0];
        s->range[i][1][lane] = in->range[i][1];
        s->stand_target[i][lane] = in->stand[i];
    }
    for (i = 0; i < sc->npush; i++) {
        s->push_from[i][lane] = in->push_from[i];
        s->push_until[i][lane] = in->push_until[i];
        for (k = 0; k < 3; k++) {
            s->push_point[i][k][lane] = in->push_point[i][k];
            s->push_force[i][k][lane] = in->push_force[i][k];
        }
    }
}

/* whether src has genomes waiting for idle lanes now (tnl_source.waiting) */
static int lanes_waiting(const tnl_source *src)
{
    return src->waiting && src->waiting(src->user);
}

/* the next genome into lane, or the lane idle (at the start pose) when there is none */
static void lanes_refill(const tn_scenario *sc, tnl_state *s, const tnl_source *src, int lane,
                         double *genes)
{
    tnl_lane fresh;
    int ticket = src->take(src->user, genes);
    lanes_fresh(sc, s, src, ticket, genes, &fresh);
    lanes_resume(sc, s, lane, &fresh);
}

static double lanes_damage(const tn_model *m, const tnl_state *s, int lane)
{
    double d = 0.0;
    int l;
    for (l = 0; l < m->nlink; l++)
        d += m->link_damage_weight[l] * s->peak[l][lane];
    return d;
}

/* lane's time and vertical floor forces into s->view as tn_step leaves a state */
static void lanes_view(const tn_model *m, tnl_state *s, int lane)
{
    tn_state *v = &s->view;
    int l;
    v->time = s->time[lane];
    for (l = 0; l < m->nlink; l++)
        v->link_floor_force[l][2] = s->link_floor_force[l][2][lane];
}

/* the rest of lane's state into s->view as far as asked: q, v and the horizontal floor forces
 * (coords), tn_kinematics' link outputs for the links in `links` (a bit per link) */
static void lanes_view_more(const tn_model *m, tnl_state *s, int lane, int coords,
                            uint64_t links)
{
    tn_state *v = &s->view;
    int i, l, k;
    if (coords) {
        for (i = 0; i < m->nq; i++)
            v->q[i] = s->q[i][lane];
        for (i = 0; i < m->nv; i++)
            v->v[i] = s->v[i][lane];
        for (l = 0; l < m->nlink; l++)
            for (k = 0; k < 2; k++)
                v->link_floor_force[l][k] = s->link_floor_force[l][k][lane];
    }
    for (l = 0; l < m->nlink; l++) {
        int b = m->link_body[l];
        double R[9], vel[6];
        if (!(links >> l & 1))
            continue;
        for (k = 0; k < 9; k++)
            R[k] = s->work.body[b].R[k][lane];
        for (k = 0; k < 6; k++)
            vel[k] = s->work.body[b].vel[k][lane];
        memcpy(v->link_rot[l], R, sizeof R);
        for (k = 0; k < 3; k++)
            v->link_pos[l][k] = s->work.body[b].p[k][lane];
        tni_mat_vec(R, vel + 3, v->link_vel[l]);
        tni_mat_vec(R, vel, v->link_vel[l] + 3);
    }
}

/* the watch's look at lane after a step (or at its start): non-zero ends it. The view holds
 * what the watch reads of it (tnl_watch.reads) */
static int lanes_watch(const tn_model *m, tnl_state *s, const tnl_source *src, int lane)
{
    const tnl_watch *w = src->watch;
    uint64_t links = ~(uint64_t)0;
    int coords = 1;
    if (!w || !w->step)
        return 0;
    lanes_view(m, s, lane);
    if (w->reads) {
        coords = 0;
        links = w->reads(src->user, s->ticket[lane], m, &s->view, &coords);
    }
    lanes_view_more(m, s, lane, coords, links);
    return w->step(src->user, s->ticket[lane], m, &s->view);
}

/* lane's episode over: the watch told (its last state whole), the damage given */
static void lanes_end(const tn_model *m, tnl_state *s, const tnl_source *src, int lane,
                      tn_episode_end why, int finite)
{
    if (src->watch && src->watch->end && finite) {
        lanes_view(m, s, lane);
        lanes_view_more(m, s, lane, 1, ~(uint64_t)0);
    }
    if (src->watch && src->watch->end)
        src->watch->end(src->user, s->ticket[lane], finite ? TN_OK : TN_ERR_NONFINITE, why,
                        finite ? &s->view : NULL);
    src->put(src->user, s->ticket[lane], finite ? lanes_damage(m, s, lane) : INFINITY);
}

/* the start of every lane just loaded (fresh): watched, or ended when its watch says so */
static int lanes_start(const tn_scenario *sc, tnl_state *s, const tnl_source *src,
                       const int *fresh, double *genes)
{
    int lane, reloaded = 0;
    for (lane = 0; lane < TNI_W; lane++)
        while (fresh[lane] && s->ticket[lane] >= 0 && lanes_watch(&sc->model, s, src, lane)) {
            lanes_end(&sc->model, s, src, lane, TN_END_CALLER, 1);
            lanes_refill(sc, s, src, lane, genes);
            tw_kinematics_bodies(&sc->model, s);
            reloaded = 1;
        }
    return reloaded;
}

/* Runs the episode of every genome src gives, TNI_W at a time: first the hand->n handed over
 * (lanes_save), and hands its own over once src is drained and at most hand->narrow run. */
static void lanes_run(const tn_scenario *sc, tnl_state *s, const tnl_source *src,
                      tnl_handoff *hand)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep;
    double genes[2 * TN_MAX_DOFS] = {0};
    long nstep = (long)(sc->duration / h + 0.5);
    int lane, l, j, active, fresh[TNI_W];
    /* the input of the one-by-one episode (tn_episode_run): no torques or point forces, the
     * scenario's pushes, its control with zero target velocities (tn_fitness_control) unless
     * a watch gives the lanes more than genomes (then the scenario's control as it is) */
    tn_input_clear(&s->in);
    s->in.npush = sc->npush;
    memcpy(s->in.push, sc->push, sizeof s->in.push);
    s->control = sc->control;
    if (!src->watch)
        for (j = 0; j < m->ndof; j++)
            s->control.target_vel[j] = 0.0;
    s->in.control = &s->control;
    for (lane = 0, active = 0; lane < TNI_W; lane++) {
        if ((fresh[lane] = lane >= hand->n))
            lanes_refill(sc, s, src, lane, genes);
        else
            lanes_resume(sc, s, lane, &hand->lane[lane]);
        active += s->ticket[lane] >= 0;
    }
    hand->n = 0;
    tw_kinematics_bodies(m, s);
    if (nstep < 1) { /* no step: nothing can touch, D = 0; the start alone is watched */
        for (lane = 0; lane < TNI_W; lane++)
            for (; s->ticket[lane] >= 0; lanes_refill(sc, s, src, lane, genes)) {
                tw_kinematics_bodies(m, s);
                lanes_end(m, s, src, lane,
                          lanes_watch(m, s, src, lane) ? TN_END_CALLER : TN_END_DURATION, 1);
            }
        return;
    }
    lanes_start(sc, s, src, fresh, genes);
    for (lane = 0, active = 0; lane < TNI_W; lane++)
        active += s->ticket[lane] >= 0;
    while (active > 0) {
        tw_mask finite, rest = TW_NONE;
        int reloaded = 0;
        /* a lane idles only once src has no genome left (or none waiting): the rest in
         * narrower lanes */
        if (active <= hand->narrow && !lanes_waiting(src)) {
            for (lane = 0; lane < TNI_W; lane++)
                if (s->ticket[lane] >= 0)
                    lanes_save(sc, s, lane, &hand->lane[hand->n++]);
            return;
        }
        finite = lanes_step(m, s);
        for (l = 0; l < m->nlink; l++) {
            tw fz = s->link_floor_force[l][2];
            s->peak[l] = tw_sel(TW_GT(fz, s->peak[l]), fz, s->peak[l]);
        }
        /* at rest: every link slow for rest_time, once the pushes and the reaction began */
        if (sc->rest_time > 0) {
            tw speed = tw_max_link_speed(m, s);
            tw still = tw_sel(TW_LT(speed, tw_all(sc->rest_speed)), s->still + h, tw_all(0.0));
            s->still = tw_sel(TW_GT(s->time, s->quiet_from), still, s->still);
            rest = TW_GE(s->still, tw_all(sc->rest_time));
        }
        for (lane = 0; lane < TNI_W; lane++) {
            fresh[lane] = 0;
            if (s->ticket[lane] < 0)
                continue;
            if (!finite[lane])
                lanes_end(m, s, src, lane, TN_END_DURATION, 0);
            else if (lanes_watch(m, s, src, lane))
                lanes_end(m, s, src, lane, TN_END_CALLER, 1);
            else if (rest[lane])
                lanes_end(m, s, src, lane, TN_END_REST, 1);
            else if (++s->steps[lane] >= nstep)
                lanes_end(m, s, src, lane, TN_END_DURATION, 1);
            else
                continue;
            lanes_refill(sc, s, src, lane, genes);
            active -= s->ticket[lane] < 0;
            fresh[lane] = reloaded = 1;
        }
        if (active < TNI_W && lanes_waiting(src)) /* genomes came for the idle lanes */
            for (lane = 0; lane < TNI_W; lane++)
                if (s->ticket[lane] < 0) {
                    lanes_refill(sc, s, src, lane, genes);
                    if (s->ticket[lane] >= 0)
                        active++, fresh[lane] = reloaded = 1;
                }
        if (reloaded) {
            tw_kinematics_bodies(m, s);
            if (lanes_start(sc, s, src, fresh, genes))
                for (lane = 0, active = 0; lane < TNI_W; lane++)
                    active += s->ticket[lane] >= 0;
        }
    }
}

#endif
