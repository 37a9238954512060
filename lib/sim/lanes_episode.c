/* Lanes: the RK4 step (integrate.c) and the falling fitness's episode (episode.c, fitness.c)
 * on TNL_W lanes, each lane refilled with the next genome as soon as its episode ends. */
#define TNI_LANES_IMPL
#include "engine/internal.h"
#include "sim.h"
#include "engine/lanes.h"

#include <stdint.h>
#include <stdlib.h>

#if TNI_LANES

tnl_state *tni_lanes_new(void)
{
    /* the vectors need 32-byte alignment, more than malloc promises */
    unsigned char *raw = malloc(sizeof(tnl_state) + 32 + sizeof(void *)), *at;
    if (!raw)
        return NULL;
    at = raw + sizeof(void *);
    at += (32 - (uintptr_t)at % 32) % 32;
    memcpy(at - sizeof(void *), &raw, sizeof(void *));
    memset(at, 0, sizeof(tnl_state));
    return (tnl_state *)(void *)at;
}

void tni_lanes_free(tnl_state *s)
{
    void *raw;
    if (!s)
        return;
    memcpy(&raw, (unsigned char *)s - sizeof(void *), sizeof(void *));
    free(raw);
}

/* q's rate (q_rate of integrate.c) from the stage's root rotation R[0] */
static void q_rate(const tn_model *m, tnl_state *s)
{
    const tnl_v *v = s->v, *u = s->q + 3, *w = s->v + 3;
    tnl_v *qdot = s->kq;
    int j;
    tnl_mat_vec(s->R[0], v, qdot);
    qdot[3] = 0.5 * (-u[1] * w[0] - u[2] * w[1] - u[3] * w[2]);
    qdot[4] = 0.5 * (u[0] * w[0] + u[2] * w[2] - u[3] * w[1]);
    qdot[5] = 0.5 * (u[0] * w[1] + u[3] * w[0] - u[1] * w[2]);
    qdot[6] = 0.5 * (u[0] * w[2] + u[1] * w[1] - u[2] * w[0]);
    for (j = 0; j < m->ndof; j++)
        qdot[7 + j] = v[6 + j];
}

/* One RK4 step (step_rk4 of integrate.c); the kinematics of s->q, s->v are current. Returns
 * the lanes whose q and v stayed finite. */
static tnl_m step(const tn_scenario *sc, tnl_state *s)
{
    static const double stage_dt[4] = {0.0, 0.5, 0.5, 1.0}, weight[4] = {1, 2, 2, 1};
    const tn_model *m = &sc->model;
    double h = m->opt.timestep;
    tnl_v t0 = s->time, n;
    tnl_m finite = ~(tnl_m){0};
    int nq = m->nq, nv = m->nv, st, i;
    s->step_start = t0;
    tnl_copy(s->q0, s->q, nq);
    tnl_copy(s->v0, s->v, nv);
    for (st = 0; st < 4; st++) {
        double a = stage_dt[st] * h, w = weight[st];
        if (st > 0) {
            for (i = 0; i < nq; i++)
                s->q[i] = s->q0[i] + a * s->kq[i];
            for (i = 0; i < nv; i++)
                s->v[i] = s->v0[i] + a * s->qacc[i];
            tnl_kinematics(m, s);
        }
        s->time = t0 + a;
        tnl_forces(sc, s);
        tnl_aba(m, s);
        q_rate(m, s);
        for (i = 0; i < nq; i++)
            s->sq[i] = st ? s->sq[i] + w * s->kq[i] : s->kq[i];
        for (i = 0; i < nv; i++)
            s->sv[i] = st ? s->sv[i] + w * s->qacc[i] : s->qacc[i];
    }
    for (i = 0; i < nq; i++)
        s->q[i] = s->q0[i] + h / 6.0 * s->sq[i];
    for (i = 0; i < nv; i++)
        s->v[i] = s->v0[i] + h / 6.0 * s->sv[i];
    n = tnl_sqrt(s->q[3] * s->q[3] + s->q[4] * s->q[4] + s->q[5] * s->q[5] + s->q[6] * s->q[6]);
    s->q[3] /= n; s->q[4] /= n; s->q[5] /= n; s->q[6] /= n;
    for (i = 0; i < nq; i++)
        finite &= (tnl_m)(s->q[i] - s->q[i] == 0.0);
    for (i = 0; i < nv; i++)
        finite &= (tnl_m)(s->v[i] - s->v[i] == 0.0);
    s->time = t0 + h;
    return finite;
}

/* the fastest speed of any link's CoM (episode.c's max_link_speed) */
static tnl_v max_link_speed(const tn_model *m, const tnl_state *s)
{
    tnl_v top = tnl_all(0.0);
    int l;
    for (l = 0; l < m->nlink; l++) {
        int b = m->link_body[l];
        const tnl_v *R = s->R[b], *p = s->p[b], *vel = s->vel[b];
        tnl_v c[3], d[3], lin[3], ang[3], t[3], v[3], sp;
        tnl_all3(m->link_com[l], t);
        tnl_mat_vec(R, t, t);
        c[0] = p[0] + t[0]; c[1] = p[1] + t[1]; c[2] = p[2] + t[2];
        tnl_mat_vec(R, vel + 3, lin);
        tnl_mat_vec(R, vel, ang);
        d[0] = c[0] - p[0]; d[1] = c[1] - p[1]; d[2] = c[2] - p[2];
        tnl_cross(ang, d, t);
        v[0] = lin[0] + t[0]; v[1] = lin[1] + t[1]; v[2] = lin[2] + t[2];
        sp = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        top = tnl_sel((tnl_m)(sp > top), sp, top);
    }
    return tnl_sqrt(top);
}

/* lane `lane` at the scenario's settled start, with the genome's kp and targets */
static void load(const tn_scenario *sc, tnl_state *s, int lane, const double *genes)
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
            s->anchor[l][k][0][lane] = sc->start_anchor[l][k][0];
            s->anchor[l][k][1][lane] = sc->start_anchor[l][k][1];
            s->stuck[l][k][lane] = sc->start_stuck[l][k] ? -1 : 0;
        }
        s->peak[l][lane] = 0.0;
    }
    s->time[lane] = 0.0;
    s->still[lane] = 0.0;
    s->steps[lane] = 0;
}

/* the next genome into lane, or the lane idle (at the start pose) when there is none */
static void refill(const tn_scenario *sc, tnl_state *s, const tnl_source *src, int lane,
                   double *genes)
{
    s->ticket[lane] = src->take(src->user, genes);
    load(sc, s, lane, genes);
}

static double damage(const tn_model *m, const tnl_state *s, int lane)
{
    double d = 0.0;
    int l;
    for (l = 0; l < m->nlink; l++)
        d += m->link_damage_weight[l] * s->peak[l][lane];
    return d;
}

void tni_lanes_run(const tn_scenario *sc, tnl_state *s, const tnl_source *src)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep, quiet_from = tni_quiet_from(sc, sc->control.onset);
    double genes[2 * TN_MAX_DOFS] = {0};
    long nstep = (long)(sc->duration / h + 0.5);
    int lane, l, active;
    for (lane = 0, active = 0; lane < TNL_W; lane++) {
        refill(sc, s, src, lane, genes);
        active += s->ticket[lane] >= 0;
    }
    if (nstep < 1) { /* no step: nothing can touch, D = 0 */
        for (lane = 0; lane < TNL_W; lane++)
            for (; s->ticket[lane] >= 0; refill(sc, s, src, lane, genes))
                src->put(src->user, s->ticket[lane], 0.0);
        return;
    }
    tnl_kinematics(m, s);
    while (active > 0) {
        tnl_m finite = step(sc, s), rest = {0};
        int reloaded = 0;
        tnl_kinematics(m, s);
        tnl_contact_end(m, s);
        for (l = 0; l < m->nlink; l++)
            s->peak[l] = tnl_sel((tnl_m)(s->floor_fz[l] > s->peak[l]), s->floor_fz[l], s->peak[l]);
        if (sc->rest_time > 0) {
            tnl_v speed = max_link_speed(m, s);
            tnl_m quiet = (tnl_m)(s->time > quiet_from);
            tnl_v still = tnl_sel((tnl_m)(speed < sc->rest_speed), s->still + h, tnl_all(0.0));
            s->still = tnl_sel(quiet, still, s->still);
            rest = (tnl_m)(s->still >= sc->rest_time);
        }
        for (lane = 0; lane < TNL_W; lane++) {
            if (s->ticket[lane] < 0)
                continue;
            if (!finite[lane])
                src->put(src->user, s->ticket[lane], INFINITY);
            else if (++s->steps[lane] >= nstep || rest[lane])
                src->put(src->user, s->ticket[lane], damage(m, s, lane));
            else
                continue;
            refill(sc, s, src, lane, genes);
            active -= s->ticket[lane] < 0;
            reloaded = 1;
        }
        if (reloaded)
            tnl_kinematics(m, s);
    }
}

#endif
