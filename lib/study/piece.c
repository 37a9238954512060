/* A piece of a sweep: falls of one variant and push link, run by one worker -- side by side
 * in the lanes (lib/sim/lanes.h) when the processor and the scenario allow, else one by one
 * -- each fall's row written as it ends. Both give the same bytes: a lane steps as tn_step
 * does, and a fall sees its states through the same tnl_fall_step either way
 * (test/sweep_cli.sh compares the two). */
#include "sweep.h"
#include "sim/lanes.h"

#include <stdlib.h>
#include <string.h>

struct tnl_runner {
    tn_scenario sc;        /* the piece's variant, its push and record rate this piece's */
    tn_state *s;           /* one by one */
    void *lanes;           /* the lane state, of width `width` */
    int width;
    tnl_fall fall[8];      /* a fall per lane */
    tnl_live live[8];
    int busy[8];
};

tnl_runner *tnl_runner_new(const tn_study *st)
{
    tnl_runner *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->width = st->lanes >= 8 ? 8 : st->lanes >= 4 ? 4 : 1;
    if (!(r->s = tn_state_new(&st->base.model))) {
        tnl_runner_free(r);
        return NULL;
    }
    return r;
}

void tnl_runner_free(tnl_runner *r)
{
    if (!r)
        return;
    tn_state_free(r->s);
    tni_lanes_free(r->lanes);
    free(r);
}

/* the lanes' source: the piece's falls, begun as a lane takes them, ended as it finishes */
typedef struct source {
    const tnl_piece *p;
    tnl_runner *r;
    int next;
    long failed;
    tn_status status;
    tn_error *err;
} source;

static int take(void *user, double *genes)
{
    source *src = user;
    const tnl_piece *p = src->p;
    tnl_runner *r = src->r;
    int k = 0, j, ndof = r->sc.model.ndof;
    long i;
    if (src->status || src->next >= p->n)
        return -1;
    while (r->busy[k]) /* a lane is free, so a slot is */
        k++;
    i = p->fall[src->next++];
    if ((src->status = tnl_fall_begin(p->st, i, &p->fv[i], p->dir, p->var, &r->live[k],
                                      &r->fall[k], src->err)))
        return -1;
    for (j = 0; j < ndof; j++) {
        genes[j] = r->live[k].control.kp[j];
        genes[ndof + j] = r->live[k].control.target[j];
    }
    r->busy[k] = 1;
    return k;
}

static void input(void *user, int k, tn_push push[TN_MAX_PUSHES], double *onset)
{
    const tnl_live *lv = &((source *)user)->r->live[k];
    memcpy(push, lv->push, sizeof lv->push);
    *onset = lv->control.onset;
}

static int step(void *user, int k, const tn_model *m, const tn_state *s)
{
    return tnl_fall_step(m, s, &((source *)user)->r->live[k]);
}

static uint64_t reads(void *user, int k, const tn_model *m, const tn_state *s, int *coords)
{
    return tnl_fall_reads(m, s, &((source *)user)->r->live[k], coords);
}

static void end(void *user, int k, tn_status status, tn_episode_end why, const tn_state *last)
{
    source *src = user;
    tnl_runner *r = src->r;
    tnl_live *lv = &r->live[k];
    tn_error err;
    tn_status e = tnl_fall_end(lv, status, why, last, &err);
    if (!e)
        e = tnl_row_write(src->p->st, src->p->dir, lv->i, &src->p->fv[lv->i], &r->fall[k], &err);
    if (!e && r->fall[k].status != TN_OK)
        src->failed++;
    if (e && !src->status) {
        src->status = e;
        *src->err = err;
    }
    r->busy[k] = 0;
}

static void put(void *user, int ticket, double damage)
{
    (void)user; /* the fall's damage record has it */
    (void)ticket;
    (void)damage;
}

static tn_status run_lanes(const tnl_piece *p, tnl_runner *r, int width, long *failed,
                           tn_error *err)
{
    static const tnl_watch watch = {input, step, end, reads};
    source src;
    tnl_source lanes;
    memset(&src, 0, sizeof src);
    memset(&lanes, 0, sizeof lanes);
    src.p = p;
    src.r = r;
    src.err = err;
    lanes.take = take;
    lanes.put = put;
    lanes.user = &src;
    lanes.watch = &watch;
    tni_lanes_run(width, &r->sc, r->lanes, &lanes);
    *failed += src.failed;
    return src.status;
}

tn_status tnl_piece_run(const tnl_piece *p, tnl_runner *r, long *failed, tn_error *err)
{
    const tn_study *st = p->st;
    tnl_fall *f = &r->fall[0];
    tn_status e;
    int k, width;
    if (p->var->status != TN_OK) { /* a body the scenario cannot stand on: rows that say so */
        for (k = 0; k < p->n; k++) {
            long i = p->fall[k];
            memset(f, 0, sizeof *f);
            f->status = p->var->status;
            f->stature = p->fv[i].v[TN_VAR_STATURE];
            f->mass = p->fv[i].v[TN_VAR_MASS];
            if ((e = tnl_row_write(st, p->dir, i, &p->fv[i], f, err)))
                return e;
        }
        return TN_OK;
    }
    r->sc = p->var->sc;
    r->sc.push[0].link = p->link;
    /* a lane step costs about three single steps: lanes for half a width of falls or more */
    if ((width = tni_lanes_width(&r->sc, r->width)) > 1 && 2 * p->n >= width) {
        if (!r->lanes && !(r->lanes = tni_lanes_new(width))) /* the same width every time */
            return tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
        return run_lanes(p, r, width, failed, err);
    }
    for (k = 0; k < p->n; k++) {
        long i = p->fall[k];
        if ((e = tnl_fall_run(st, i, &p->fv[i], p->dir, p->var, &r->sc, r->s, f, err)) ||
            (e = tnl_row_write(st, p->dir, i, &p->fv[i], f, err)))
            return e;
        *failed += f->status != TN_OK;
    }
    return TN_OK;
}
