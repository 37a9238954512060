/* tentou's fall step against MuJoCo's, both compiled loops in one process, in paired rounds.
 *
 *   fall_pair MODEL.mjb START.txt [SCENARIO]
 *
 * MODEL.mjb and START.txt are what bench/mujoco_fall.py writes: the paper's humanoid as
 * MuJoCo compiles it from tentou's URDF (its collision boxes, a free root, a floor plane, RK4
 * at tentou's timestep, only the floor colliding with the body), its qpos at tentou's settled
 * stance, and the push (its body, force and number of steps). Each round steps the same first
 * second in both: 1000 tn_step calls from the scenario's start, and 1000 mj_step calls from
 * that stance with the push applied through xfrc_applied, as mujoco.rollout applies it. The
 * two alternate in order from round to round and the ratio is taken within each round (its
 * median printed): a machine's speed changes from minute to minute, and not alike for both.
 *
 * A round also times the same second as the GA runs many falls at its best: LANES copies of
 * the fall side by side in SIMD lanes (tn_fitness_eval_many: the episode of the scenario's own
 * reflex, cut at the same 1000 steps), per fall and step. MuJoCo has no such path on one
 * core, so its figure is the same mj_step loop. Every lane's damage must be the one-by-one
 * episode's to the bit.
 *
 * Built and run by bench/mujoco_pair.sh against the libmujoco.so of the mujoco wheel. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#include "tentou.h"
#include "../timing.h"

#define ROUNDS 15
#define STEPS 1000
#define LANES 8
#define MAX_QPOS 256

/* what START.txt says: "qpos N x1 .. xN", "push BODY STEPS FX FY FZ" */
typedef struct {
    double qpos[MAX_QPOS];
    int nq, body, steps;
    double force[3];
} start_info;

static int read_start(const char *path, start_info *st)
{
    FILE *f = fopen(path, "r");
    char key[32];
    int i, ok = 1, seen = 0;
    if (!f) {
        fprintf(stderr, "fall_pair: %s: cannot open\n", path);
        return 0;
    }
    memset(st, 0, sizeof *st);
    while (ok && fscanf(f, "%31s", key) == 1) {
        if (!strcmp(key, "qpos")) {
            ok = fscanf(f, "%d", &st->nq) == 1 && st->nq > 0 && st->nq <= MAX_QPOS;
            for (i = 0; ok && i < st->nq; i++)
                ok = fscanf(f, "%lf", &st->qpos[i]) == 1;
            seen |= 1;
        } else if (!strcmp(key, "push")) {
            ok = fscanf(f, "%d %d %lf %lf %lf", &st->body, &st->steps, &st->force[0],
                        &st->force[1], &st->force[2]) == 5;
            seen |= 2;
        } else
            ok = 0;
    }
    fclose(f);
    if (!ok || seen != 3) {
        fprintf(stderr, "fall_pair: %s: expected lines \"qpos N ...\" and \"push B S FX FY FZ\"\n",
                path);
        return 0;
    }
    return 1;
}

/* ns per step of tentou's first second (the bare loop of bench_fall) */
static double tentou_second(tn_scenario *sc, tn_state *s, const tn_input *in)
{
    double t0;
    int i;
    tn_scenario_start(sc, s, NULL);
    t0 = now_ns();
    for (i = 0; i < STEPS; i++)
        if (tn_step(&sc->model, in, s) != TN_OK) {
            fprintf(stderr, "fall_pair: tentou's step %d failed\n", i);
            exit(1);
        }
    return (now_ns() - t0) / STEPS;
}

/* ns per fall and step of n copies of the first second on f (side by side where f has lanes),
 * their damages into out */
static double episodes_second(tn_fitness *f, const double *genes, int n, double *out)
{
    double t0;
    int i;
    t0 = now_ns();
    tn_fitness_eval_many(f, genes, n, out, 0);
    for (i = 0; i < n; i++)
        if (!(out[i] < 1e300)) {
            fprintf(stderr, "fall_pair: episode %d of the first second failed\n", i);
            exit(1);
        }
    return (now_ns() - t0) / ((double)n * STEPS);
}

/* MuJoCo's warnings on stderr, not in a MUJOCO_LOG.TXT of the current folder */
static void mujoco_warning(const char *msg)
{
    fprintf(stderr, "fall_pair: MuJoCo: %s\n", msg);
}

/* how many warnings MuJoCo counted in d since its reset */
static long mujoco_warnings(const mjData *d)
{
    long n = 0;
    int i;
    for (i = 0; i < mjNWARNING; i++)
        n += d->warning[i].number;
    return n;
}

/* ns per step of MuJoCo's first second from the same stance, pushed the same; none if
 * MuJoCo warned (a diverging step makes its times meaningless) */
static double mujoco_second(const mjModel *m, mjData *d, const start_info *st)
{
    double t0, ns;
    int i;
    mj_resetData(m, d);
    memcpy(d->qpos, st->qpos, sizeof(double) * (size_t)m->nq);
    mj_forward(m, d);
    t0 = now_ns();
    for (i = 0; i < STEPS; i++) {
        double *x = d->xfrc_applied + 6 * st->body;
        int k;
        for (k = 0; k < 3; k++)
            x[k] = i < st->steps ? st->force[k] : 0.0;
        mj_step(m, d);
    }
    ns = (now_ns() - t0) / STEPS;
    if (mujoco_warnings(d) > 0) {
        fprintf(stderr, "fall_pair: MuJoCo warned %ld times in the first second: no timing\n",
                mujoco_warnings(d));
        exit(1);
    }
    return ns;
}

/* what tentou said went wrong, on stderr; the exit status */
static int tentou_failed(const tn_error *err)
{
    char buf[600];
    tn_error_format(err, buf, sizeof buf);
    fprintf(stderr, "fall_pair: %s\n", buf);
    return 1;
}

/* whether START.txt pushes as the scenario does: its one push, from time 0, for as many steps
 * and with the same force (the two are written apart, by the scenario and by mujoco_fall.py) */
static int same_push(const tn_scenario *sc, const start_info *st)
{
    const tn_push *p = &sc->push[0];
    long steps = (long)(p->duration / sc->model.opt.timestep + 0.5);
    return sc->npush == 1 && p->start == 0.0 && steps == st->steps &&
           !memcmp(p->force, st->force, sizeof p->force);
}

static double median(double *x, int n)
{
    qsort(x, (size_t)n, sizeof(double), cmp_double);
    return x[n / 2];
}

int main(int argc, char **argv)
{
    static tn_scenario sc;
    const char *path = argc > 3 ? argv[3] : "models/scenarios/paper-push.yaml";
    double tn[ROUNDS], mj[ROUNDS], ln[ROUNDS], one[ROUNDS], ratio[ROUNDS], lratio[ROUNDS], mid;
    double genes[LANES * 2 * TN_MAX_DOFS];
    double d_lanes[LANES], d_one;
    tn_fitness *f, *f1;
    start_info st;
    tn_error err;
    tn_state *s;
    tn_input in;
    mjModel *m;
    mjData *d;
    int r, i, ncon, ngene;
    if (argc < 3) {
        fprintf(stderr, "usage: fall_pair MODEL.mjb START.txt [SCENARIO]\n");
        return 2;
    }
    if (!read_start(argv[2], &st))
        return 1;
    mju_user_warning = mujoco_warning;
    m = mj_loadModel(argv[1], NULL);
    if (!m) {
        fprintf(stderr, "fall_pair: %s: MuJoCo cannot load it\n", argv[1]);
        return 1;
    }
    if (m->nq != st.nq || st.body < 0 || st.body >= m->nbody) {
        fprintf(stderr, "fall_pair: %s does not fit %s (nq %ld, %ld bodies)\n", argv[2], argv[1],
                (long)m->nq, (long)m->nbody);
        return 1;
    }
    d = mj_makeData(m);
    if (tn_scenario_load(&sc, path, NULL, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK) {
        return tentou_failed(&err);
    }
    if (!same_push(&sc, &st)) {
        fprintf(stderr, "fall_pair: %s pushes otherwise than %s (one push from 0 s of %d steps "
                "with force %g %g %g)\n", path, argv[2], st.steps, st.force[0], st.force[1],
                st.force[2]);
        return 1;
    }
    s = tn_state_new(&sc.model);
    /* the episodes: the scenario's own reflex, the first second, no early stop */
    sc.duration = STEPS * sc.model.opt.timestep;
    sc.rest_time = 0.0;
    ngene = tn_fitness_ngene(&sc);
    for (i = 0; i < LANES; i++)
        tn_fitness_genes(&sc, &sc.control, genes + i * ngene);
    if (tn_fitness_new(&f, &sc, 1, &err) != TN_OK || tn_fitness_new(&f1, &sc, 1, &err) != TN_OK ||
        tn_fitness_use_lanes(f1, 1, &err) != TN_OK) {
        return tentou_failed(&err);
    }
    tn_input_clear(&in);
    in.npush = sc.npush;
    memcpy(in.push, sc.push, sizeof in.push);
    in.control = &sc.control;
    tentou_second(&sc, s, &in); /* both warm before the first round */
    mujoco_second(m, d, &st);
    episodes_second(f, genes, LANES, d_lanes);
    for (r = 0; r < ROUNDS; r++) {
        double a[3];
        if (r % 2)
            mj[r] = mujoco_second(m, d, &st);
        for (i = 0; i < 3; i++)
            a[i] = tentou_second(&sc, s, &in);
        tn[r] = median(a, 3);
        ln[r] = episodes_second(f, genes, LANES, d_lanes);
        one[r] = episodes_second(f1, genes, 1, &d_one);
        for (i = 0; i < LANES; i++)
            if (memcmp(&d_lanes[i], &d_one, sizeof d_one)) {
                fprintf(stderr, "fall_pair: lane %d's damage %.17g is not the one-by-one %.17g\n",
                        i, d_lanes[i], d_one);
                return 1;
            }
        if (r % 2 == 0)
            mj[r] = mujoco_second(m, d, &st);
        ratio[r] = tn[r] / mj[r];
        lratio[r] = ln[r] / mj[r];
    }
    ncon = (int)d->ncon;
    printf("tentou against MuJoCo %s, both in C loops in one process: the first second of the "
           "fall, %d paired rounds\n", mj_versionString(), ROUNDS);
    printf("  MuJoCo RK4 step, floor only %9.1f ns   (mj_step; %d contacts at the end)\n",
           median(mj, ROUNDS), ncon);
    printf("  tentou RK4 step, contacts   %9.1f ns   (tn_step; %d contacts at the end)\n",
           median(tn, ROUNDS), s->ncontact);
    mid = median(ratio, ROUNDS); /* ratio is sorted now */
    printf("  tentou / MuJoCo                %6.3f      (median of the rounds' ratios, %.3f to "
           "%.3f; target <= 0.08)\n", mid, ratio[0], ratio[ROUNDS - 1]);
    printf("  tentou, the fall's episode    %9.1f ns   (a step; one by one, the damage kept)\n",
           median(one, ROUNDS));
    printf("  tentou, %d falls side by side %9.1f ns   (a fall's step; %s)\n", LANES,
           median(ln, ROUNDS), tn_fitness_path(f));
    mid = median(lratio, ROUNDS);
    printf("  side by side / MuJoCo          %6.3f      (median of the rounds' ratios, %.3f to "
           "%.3f)\n", mid, lratio[0], lratio[ROUNDS - 1]);
    tn_fitness_free(f);
    tn_fitness_free(f1);
    tn_state_free(s);
    mj_deleteData(d);
    mj_deleteModel(m);
    return 0;
}
