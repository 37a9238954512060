/* Tests of the genetic algorithm (tentou/ga.h) and its random streams (tentou/rng.h):
 * convergence on sphere and Rastrigin, bit-identical results across thread counts and across
 * a checkpoint/resume, refusal of bad checkpoints and bad parameters. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "tentou.h"
#include "tentou/ga.h"
#include "tentou/rng.h"
#include "writes.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846
#define N 10 /* dimensions of the test functions */

/* ---- fitness functions; minimum 0 at the origin ---- */

static double sphere(const double *x, int n, void *user, int worker)
{
    double s = 0.0;
    int i;
    (void)user;
    (void)worker;
    for (i = 0; i < n; i++)
        s += x[i] * x[i];
    return s;
}

static double rastrigin(const double *x, int n, void *user, int worker)
{
    double s = 10.0 * n;
    int i;
    (void)user;
    (void)worker;
    for (i = 0; i < n; i++)
        s += x[i] * x[i] - 10.0 * cos(2.0 * PI * x[i]);
    return s;
}

/* sphere, but NaN in one corner of the space and +inf in another: never a crash, always worst */
static double sphere_holes(const double *x, int n, void *user, int worker)
{
    if (x[0] > 3.0)
        return NAN;
    if (x[1] > 3.0)
        return INFINITY;
    return sphere(x, n, user, worker);
}

/* records which workers were used, burns a little time so threads overlap */
typedef struct workers_seen {
    int seen[64];
} workers_seen;

static double sphere_slow(const double *x, int n, void *user, int worker)
{
    workers_seen *ws = user;
    volatile double acc = 0.0;
    int k;
    for (k = 0; k < 2000; k++)
        acc += sin((double)k);
    if (ws && worker >= 0 && worker < 64)
        ws->seen[worker] = 1; /* each worker writes only its own slot */
    return rastrigin(x, n, NULL, worker) + 0.0 * acc;
}

/* ---- helpers ---- */

static double lo10[N], hi10[N];

static tn_ga_problem problem(tn_ga_fitness f, void *user)
{
    tn_ga_problem pb;
    int i;
    for (i = 0; i < N; i++) {
        lo10[i] = -5.12;
        hi10[i] = 5.12;
    }
    memset(&pb, 0, sizeof pb);
    pb.ngene = N;
    pb.lo = lo10;
    pb.hi = hi10;
    pb.fitness = f;
    pb.user = user;
    pb.fingerprint = tn_ga_hash(TN_GA_HASH_INIT, "rastrigin-10", 12);
    return pb;
}

/* the per-generation history, for bit-identical comparisons */
#define MAXGEN 512
typedef struct history {
    int n;
    int gen[MAXGEN];
    double best[MAXGEN], mean[MAXGEN], worst[MAXGEN], std[MAXGEN];
    long evals[MAXGEN];
    int invalid[MAXGEN];
    int stop_at; /* the callback asks to stop after this generation; -1: never */
} history;

static int record(const tn_ga_progress *p, void *user)
{
    history *h = user;
    if (h->n < MAXGEN) {
        h->gen[h->n] = p->generation;
        h->best[h->n] = p->best;
        h->mean[h->n] = p->mean;
        h->worst[h->n] = p->worst;
        h->std[h->n] = p->std;
        h->evals[h->n] = p->evaluations;
        h->invalid[h->n] = p->invalid;
        h->n++;
    }
    return p->generation == h->stop_at;
}

static void append(history *dst, const history *src)
{
    int i;
    for (i = 0; i < src->n && dst->n < MAXGEN; i++, dst->n++) {
        dst->gen[dst->n] = src->gen[i];
        dst->best[dst->n] = src->best[i];
        dst->mean[dst->n] = src->mean[i];
        dst->worst[dst->n] = src->worst[i];
        dst->std[dst->n] = src->std[i];
        dst->evals[dst->n] = src->evals[i];
        dst->invalid[dst->n] = src->invalid[i];
    }
}

static void history_init(history *h)
{
    memset(h, 0, sizeof *h);
    h->stop_at = -1;
}

static tn_ga *make(const tn_ga_problem *pb, const tn_ga_params *p)
{
    tn_ga *ga = NULL;
    tn_error err;
    tn_status st = tn_ga_new(&ga, pb, p, &err);
    if (st != TN_OK)
        fail_msg("tn_ga_new: %s", err.message);
    return ga;
}

static int run(tn_ga *ga, history *h, const char *checkpoint)
{
    tn_ga_run_opts o;
    tn_error err;
    int rc;
    memset(&o, 0, sizeof o);
    o.callback = h ? record : NULL;
    o.callback_user = h;
    o.checkpoint = checkpoint;
    rc = tn_ga_run(ga, &o, &err);
    if (rc != TN_OK && rc != TN_GA_STOPPED)
        fail_msg("tn_ga_run: %s", err.message);
    return rc;
}

/* the complete observable state, to prove that a refused load changed nothing */
typedef struct snapshot {
    int generation;
    long evaluations;
    double best_fit, best[N];
    double fit[64], genes[64][N];
} snapshot;

static void snap(const tn_ga *ga, snapshot *s)
{
    int i;
    memset(s, 0, sizeof *s);
    s->generation = tn_ga_generation(ga);
    s->evaluations = tn_ga_evaluations(ga);
    s->best_fit = tn_ga_best(ga, s->best);
    for (i = 0; i < tn_ga_population(ga) && i < 64; i++)
        s->fit[i] = tn_ga_individual(ga, i, s->genes[i]);
}

static char tmpdir[256];

static const char *tmp_path(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

static int setup_dir(void **state)
{
    const char *t = getenv("TMPDIR");
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "%s/tentou-ga-XXXXXX", t && t[0] ? t : "/tmp");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown_dir(void **state)
{
    const char *names[] = {"a.ckpt", "b.ckpt", "bad.ckpt", "stop.ckpt"};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        unlink(tmp_path(names[i]));
    return rmdir(tmpdir);
}

static long read_file(const char *path, char *buf, long cap)
{
    FILE *f = fopen(path, "rb");
    long n;
    assert_non_null(f);
    n = (long)fread(buf, 1, (size_t)cap, f);
    fclose(f);
    return n;
}

static void write_file(const char *path, const char *buf, long n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(buf, 1, (size_t)n, f), (size_t)n);
    fclose(f);
}

/* ---- random streams ---- */

static void test_rng_streams(void **state)
{
    tn_rng a = tn_rng_stream(1, 2, 3), b = tn_rng_stream(1, 2, 3), c = tn_rng_stream(1, 2, 4);
    double sum = 0.0, sq = 0.0;
    long count[7] = {0};
    int i, same = 0;
    (void)state;
    for (i = 0; i < 1000; i++) {
        uint64_t x = tn_rng_u64(&a);
        assert_true(x == tn_rng_u64(&b)); /* same key, same sequence */
        same += x == tn_rng_u64(&c);
    }
    assert_int_equal(same, 0); /* neighbouring keys are unrelated */
    a = tn_rng_stream(7, 0, 0);
    for (i = 0; i < 100000; i++) {
        double u = tn_rng_uniform(&a);
        assert_true(u >= 0.0 && u < 1.0);
        sum += u;
        sq += u * u;
        count[tn_rng_below(&a, 7)]++;
    }
    /* mean 1/2 and variance 1/12 to within ~5 standard errors */
    assert_true(fabs(sum / 1e5 - 0.5) < 0.005);
    assert_true(fabs(sq / 1e5 - sum * sum / 1e10 - 1.0 / 12.0) < 0.002);
    for (i = 0; i < 7; i++) /* 100000/7 = 14286 each, sd ~ 111 */
        assert_true(labs(count[i] - 14286) < 600);
    assert_int_equal(tn_rng_below(&a, 1), 0);
}

/* ---- convergence ---- */

/* sphere in 10-D on [-5.12, 5.12]: the paper's settings (population 30, 500 generations, SBX
 * 15, polynomial mutation 20 at 1/n, one elite), seed 1, reach f < 1e-3 with |x_i| < 0.05 */
static void test_sphere(void **state)
{
    tn_ga_problem pb = problem(sphere, NULL);
    tn_ga_params p;
    tn_ga *ga;
    double x[N], f0, f;
    int i;
    (void)state;
    tn_ga_params_default(&p);
    ga = make(&pb, &p);
    assert_int_equal(tn_ga_generation(ga), -1);
    assert_true(isinf(tn_ga_best(ga, NULL)));
    assert_int_equal(run(ga, NULL, NULL), TN_OK);
    f = tn_ga_best(ga, x);
    assert_true(f < 1e-3);
    assert_true(f == sphere(x, N, NULL, 0)); /* the reported fitness is the genome's */
    for (i = 0; i < N; i++)
        assert_true(fabs(x[i]) < 0.05);
    assert_int_equal(tn_ga_generation(ga), 500);
    assert_int_equal(tn_ga_evaluations(ga), 30 + 500 * 29); /* the elite is not re-evaluated */
    f0 = tn_ga_individual(ga, 0, NULL);
    assert_true(f0 >= f);
    tn_ga_free(ga);

    /* BLX-alpha 0.5 on the same problem: f < 1e-2 */
    p.crossover = TN_GA_BLX;
    ga = make(&pb, &p);
    assert_int_equal(run(ga, NULL, NULL), TN_OK);
    assert_true(tn_ga_best(ga, NULL) < 1e-2);
    tn_ga_free(ga);
}

/* Rastrigin in 10-D on [-5.12, 5.12] (local minima at every integer point, the nearest with
 * f ~ 1): population 100, 500 generations, 2 elites, seed 1 reach the global basin, f < 0.1
 * with |x_i| < 0.02 */
static void test_rastrigin(void **state)
{
    tn_ga_problem pb = problem(rastrigin, NULL);
    tn_ga_params p;
    tn_ga *ga;
    history h;
    double x[N], f;
    int i;
    (void)state;
    tn_ga_params_default(&p);
    p.population = 100;
    p.elites = 2;
    ga = make(&pb, &p);
    history_init(&h);
    assert_int_equal(run(ga, &h, NULL), TN_OK);
    f = tn_ga_best(ga, x);
    assert_true(f < 0.1);
    for (i = 0; i < N; i++)
        assert_true(fabs(x[i]) < 0.02);
    /* the history: 501 reports, best never worsens with elites, and far below the start */
    assert_int_equal(h.n, 501);
    assert_int_equal(h.gen[0], 0);
    assert_int_equal(h.gen[500], 500);
    for (i = 1; i < h.n; i++) {
        assert_true(h.best[i] <= h.best[i - 1]);
        assert_true(h.best[i] <= h.mean[i] && h.mean[i] <= h.worst[i] && h.std[i] >= 0.0);
    }
    assert_true(h.best[0] > 30.0); /* a random start in 10-D is far off */
    assert_true(h.best[500] == f);
    tn_ga_free(ga);
}

/* non-finite fitness counts as worst; the run completes and finds the (finite) minimum */
static void test_nonfinite_fitness(void **state)
{
    tn_ga_problem pb = problem(sphere_holes, NULL);
    tn_ga_params p;
    tn_ga *ga;
    history h;
    double x[N];
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 100;
    ga = make(&pb, &p);
    history_init(&h);
    assert_int_equal(run(ga, &h, NULL), TN_OK);
    assert_true(tn_ga_best(ga, x) < 0.5);
    assert_true(x[0] <= 3.0 && x[1] <= 3.0);
    /* about a fifth of a uniform start falls into the holes (x0 > 3 or x1 > 3 of [-5.12, 5.12]) */
    assert_true(h.invalid[0] > 0 && h.invalid[0] < 30);
    assert_true(isfinite(h.mean[0]) && isfinite(h.worst[0]));
    tn_ga_free(ga);
}

/* log-scale genes: the fitness sees values inside [lo, hi]; the optimum is found in log space */
typedef struct log_check {
    int outside;
} log_check;

static double log_target(const double *x, int n, void *user, int worker)
{
    log_check *lc = user;
    (void)n;
    (void)worker;
    if (!(x[0] >= 0.01 && x[0] <= 1000.0) || !(x[1] >= -1.0 && x[1] <= 1.0))
        lc->outside = 1; /* single-threaded run: no race */
    return pow(log10(x[0]) - log10(50.0), 2) + x[1] * x[1];
}

static void test_log_scale(void **state)
{
    double lo[2] = {0.01, -1.0}, hi[2] = {1000.0, 1.0}, x[2];
    unsigned char lg[2] = {1, 0};
    log_check lc = {0};
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    (void)state;
    memset(&pb, 0, sizeof pb);
    pb.ngene = 2;
    pb.lo = lo;
    pb.hi = hi;
    pb.log_scale = lg;
    pb.fitness = log_target;
    pb.user = &lc;
    tn_ga_params_default(&p);
    p.generations = 200;
    ga = make(&pb, &p);
    assert_int_equal(run(ga, NULL, NULL), TN_OK);
    assert_true(tn_ga_best(ga, x) < 1e-4);
    assert_true(fabs(x[0] - 50.0) < 50.0 * 0.03); /* within 3 % of 50 */
    assert_int_equal(lc.outside, 0);
    tn_ga_free(ga);
}

/* ---- the initial population: uniform in the bounds, or around a centre ---- */

typedef struct init_seen {
    int n;
    double sum[2], sum2[2], min[2], max[2]; /* gene 0 (linear), gene 1 (log scale, in ln) */
} init_seen;

static double record_init(const double *x, int n, void *user, int worker)
{
    init_seen *s = user;
    double v[2];
    int k;
    (void)n;
    (void)worker;
    v[0] = x[0];
    v[1] = log(x[1]);
    for (k = 0; k < 2; k++) {
        s->sum[k] += v[k];
        s->sum2[k] += v[k] * v[k];
        if (s->n == 0 || v[k] < s->min[k])
            s->min[k] = v[k];
        if (s->n == 0 || v[k] > s->max[k])
            s->max[k] = v[k];
    }
    s->n++;
    return 0.0;
}

static init_seen initial_population(double spread, const double *center)
{
    static double lo[2] = {-5.12, 0.01}, hi[2] = {5.12, 1000.0};
    static unsigned char lg[2] = {0, 1};
    init_seen seen;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    memset(&seen, 0, sizeof seen);
    memset(&pb, 0, sizeof pb);
    pb.ngene = 2;
    pb.lo = lo;
    pb.hi = hi;
    pb.log_scale = lg;
    pb.init_center = center;
    pb.fitness = record_init;
    pb.user = &seen;
    tn_ga_params_default(&p);
    p.population = 2000;
    p.generations = 0;
    p.init_spread = spread;
    ga = make(&pb, &p);
    assert_int_equal(run(ga, NULL, NULL), TN_OK);
    tn_ga_free(ga);
    assert_int_equal(seen.n, 2000);
    return seen;
}

/* init_spread 0 spreads generation 0 over the whole box; init_spread s puts it around the centre
 * with a standard deviation of s x the search range (ln for log-scale genes), bounded at
 * 2 sqrt(3) of them; a spread or centre out of range is refused */
static void test_initial_spread(void **state)
{
    double center[2] = {2.0, 50.0}, width[2] = {10.24, log(1000.0 / 0.01)};
    double bad_center[2] = {6.0, 50.0}, lo[2] = {-5.12, 0.01}, hi[2] = {5.12, 1000.0};
    init_seen u = initial_population(0.0, NULL), c = initial_population(0.05, center);
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga = NULL;
    tn_error err;
    int k;
    (void)state;
    assert_true(u.min[0] < -5.0 && u.max[0] > 5.0);           /* uniform: the whole range */
    assert_true(fabs(u.sum[0] / u.n) < 0.3);
    for (k = 0; k < 2; k++) {
        double ctr = k ? log(center[1]) : center[0], mean = c.sum[k] / c.n;
        double sd = sqrt(c.sum2[k] / c.n - mean * mean), want = 0.05 * width[k];
        assert_true(fabs(mean - ctr) < 0.1 * want);
        assert_true(fabs(sd - want) < 0.05 * want);
        assert_true(c.min[k] >= ctr - 2 * sqrt(3.0) * want - 1e-12);
        assert_true(c.max[k] <= ctr + 2 * sqrt(3.0) * want + 1e-12);
    }
    memset(&pb, 0, sizeof pb);
    pb.ngene = 2;
    pb.lo = lo;
    pb.hi = hi;
    pb.fitness = record_init;
    tn_ga_params_default(&p);
    p.init_spread = 1.5;
    assert_int_equal(tn_ga_new(&ga, &pb, &p, &err), TN_ERR_ARG);
    assert_non_null(strstr(err.message, "init_spread"));
    p.init_spread = 0.1;
    pb.init_center = bad_center;
    assert_int_equal(tn_ga_new(&ga, &pb, &p, &err), TN_ERR_ARG);
    assert_non_null(strstr(err.message, "initial centre of gene 0"));
}

/* ---- determinism ---- */

static void compare_runs(const history *a, const history *b, const double *xa, const double *xb)
{
    int i;
    assert_int_equal(a->n, b->n);
    for (i = 0; i < a->n; i++) {
        assert_int_equal(a->gen[i], b->gen[i]);
        assert_memory_equal(&a->best[i], &b->best[i], sizeof(double));
        assert_memory_equal(&a->mean[i], &b->mean[i], sizeof(double));
        assert_memory_equal(&a->worst[i], &b->worst[i], sizeof(double));
        assert_memory_equal(&a->std[i], &b->std[i], sizeof(double));
        assert_int_equal(a->evals[i], b->evals[i]);
    }
    assert_memory_equal(xa, xb, N * sizeof(double));
}

/* ---- one search shared by several processes (tn_ga_problem.share) ---- */

#define NPROC 3
typedef struct shared_search {
    pthread_barrier_t barrier;
    double slot[NPROC][64]; /* each process's part of the current generation */
} shared_search;

typedef struct process {
    shared_search *all;
    int index;
    long calls; /* fitness calls this process made */
    history h;
    double best[N];
} process;

static double counted_rastrigin(const double *x, int n, void *user, int worker)
{
    ((process *)user)->calls++;
    return rastrigin(x, n, NULL, worker);
}

/* an in-memory allreduce: every process adds up all the parts in the same order */
static void share_in_memory(double *part, int n, void *user)
{
    process *me = user;
    int i, k;
    memcpy(me->all->slot[me->index], part, (size_t)n * sizeof *part);
    pthread_barrier_wait(&me->all->barrier);
    for (i = 0; i < n; i++) {
        double sum = -0.0;
        for (k = 0; k < NPROC; k++)
            sum += me->all->slot[k][i];
        part[i] = sum;
    }
    pthread_barrier_wait(&me->all->barrier); /* nobody writes the next part before all read */
}

static tn_ga_params shared_params(void)
{
    tn_ga_params p;
    tn_ga_params_default(&p);
    p.population = 31; /* not a multiple of the process count */
    p.generations = 40;
    p.elites = 2;
    return p;
}

static void *run_process(void *arg)
{
    process *me = arg;
    tn_ga_problem pb = problem(counted_rastrigin, me);
    tn_ga_params p = shared_params();
    tn_ga *ga;
    pb.share_index = me->index;
    pb.share_count = NPROC;
    pb.share = share_in_memory;
    pb.share_user = me;
    ga = make(&pb, &p);
    history_init(&me->h);
    run(ga, &me->h, NULL);
    tn_ga_best(ga, me->best);
    tn_ga_free(ga);
    return NULL;
}

/* three processes sharing a search each evaluate about a third of it and all end with the
 * history and best genome of one process searching alone, bit for bit */
static void test_shared_search(void **state)
{
    static shared_search all;
    static process procs[NPROC], alone;
    pthread_t th[NPROC];
    tn_ga_problem pb;
    tn_ga_params p = shared_params();
    tn_ga *ga;
    tn_error err;
    int k;
    (void)state;
    pthread_barrier_init(&all.barrier, NULL, NPROC);
    for (k = 0; k < NPROC; k++) {
        procs[k].all = &all;
        procs[k].index = k;
        assert_int_equal(pthread_create(&th[k], NULL, run_process, &procs[k]), 0);
    }
    for (k = 0; k < NPROC; k++)
        pthread_join(th[k], NULL);
    pthread_barrier_destroy(&all.barrier);

    pb = problem(counted_rastrigin, &alone);
    ga = make(&pb, &p);
    history_init(&alone.h);
    assert_int_equal(run(ga, &alone.h, NULL), TN_OK);
    tn_ga_best(ga, alone.best);
    tn_ga_free(ga);
    for (k = 0; k < NPROC; k++) {
        compare_runs(&alone.h, &procs[k].h, alone.best, procs[k].best);
        assert_true(procs[k].calls >= alone.calls / NPROC - 41 &&
                    procs[k].calls <= alone.calls / NPROC + 41); /* a third, +-1 a generation */
    }
    assert_int_equal(procs[0].calls + procs[1].calls + procs[2].calls, alone.calls);

    /* a share count without a share function, or an index out of range, is refused */
    pb.share_count = 2;
    pb.share = NULL;
    assert_int_equal(tn_ga_new(&ga, &pb, &p, &err), TN_ERR_ARG);
    pb.share = share_in_memory;
    pb.share_index = 2;
    assert_int_equal(tn_ga_new(&ga, &pb, &p, &err), TN_ERR_ARG);
    assert_non_null(strstr(err.message, "shared search"));
}

/* 1, 2 and 4 threads give bit-identical genomes and histories (and all threads took part) */
static void test_threads_identical(void **state)
{
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    static history h[3];
    static workers_seen ws[3];
    double x[3][N];
    int threads[3] = {1, 2, 4}, k;
    history again;
    double xr[N];
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 60;
    for (k = 0; k < 3; k++) {
        pb = problem(sphere_slow, &ws[k]);
        p.threads = threads[k];
        ga = make(&pb, &p);
        assert_int_equal(tn_ga_threads(ga), threads[k]);
        history_init(&h[k]);
        assert_int_equal(run(ga, &h[k], NULL), TN_OK);
        tn_ga_best(ga, x[k]);
        tn_ga_free(ga);
    }
    compare_runs(&h[0], &h[1], x[0], x[1]);
    compare_runs(&h[0], &h[2], x[0], x[2]);
    assert_true(ws[1].seen[0] && ws[1].seen[1]); /* both workers took part */
    assert_false(ws[0].seen[1]); /* one thread: worker 0 only */

    /* the same seed again in the same process: the same run */
    pb = problem(sphere_slow, NULL);
    p.threads = 1;
    ga = make(&pb, &p);
    history_init(&again);
    run(ga, &again, NULL);
    tn_ga_best(ga, xr);
    tn_ga_free(ga);
    compare_runs(&h[0], &again, x[0], xr);

    /* another seed gives another run */
    pb = problem(sphere_slow, NULL);
    p.threads = 1;
    p.seed = 2;
    ga = make(&pb, &p);
    history_init(&h[1]);
    run(ga, &h[1], NULL);
    assert_true(h[1].best[0] != h[0].best[0]);
    tn_ga_free(ga);

    /* threads = 0 means all cores, capped by the population */
    p.threads = 0;
    p.population = 3;
    ga = make(&pb, &p);
    assert_true(tn_ga_threads(ga) >= 1 && tn_ga_threads(ga) <= 3);
    tn_ga_free(ga);
}

/* stop after generation k, save, load into a new GA, continue: bit-identical to one run */
static void test_resume_identical(void **state)
{
    tn_ga_problem pb = problem(rastrigin, NULL);
    tn_ga_params p;
    tn_ga *ga, *gb;
    static history full, part1, part2, joined;
    double xa[N], xb[N];
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 80;
    p.elites = 2;
    p.crossover = TN_GA_BLX;

    ga = make(&pb, &p);
    history_init(&full);
    assert_int_equal(run(ga, &full, NULL), TN_OK);
    tn_ga_best(ga, xa);
    tn_ga_free(ga);

    /* first part: stopped by the callback after generation 37, checkpoint every generation */
    ga = make(&pb, &p);
    history_init(&part1);
    part1.stop_at = 37;
    assert_int_equal(run(ga, &part1, tmp_path("a.ckpt")), TN_GA_STOPPED);
    assert_int_equal(tn_ga_generation(ga), 37);
    tn_ga_free(ga); /* as if the process had ended */

    /* second part, in a fresh GA with 2 threads (threads may differ) */
    p.threads = 2;
    gb = make(&pb, &p);
    {
        tn_error err;
        assert_int_equal(tn_ga_load(gb, tmp_path("a.ckpt"), &err), TN_OK);
    }
    assert_int_equal(tn_ga_generation(gb), 37);
    history_init(&part2);
    assert_int_equal(run(gb, &part2, tmp_path("b.ckpt")), TN_OK);
    tn_ga_best(gb, xb);
    assert_int_equal(tn_ga_generation(gb), 80);
    /* run again when complete: nothing to do */
    assert_int_equal(run(gb, NULL, NULL), TN_OK);
    assert_int_equal(tn_ga_evaluations(gb), 30 + 80 * 28);
    tn_ga_free(gb);

    history_init(&joined);
    append(&joined, &part1);
    append(&joined, &part2);
    assert_int_equal(part1.n, 38);
    assert_int_equal(part2.n, 80 - 37);
    compare_runs(&full, &joined, xa, xb);
}

/* a stop flag set (as from a SIGINT handler) ends the run after the current generation, with
 * a checkpoint, and tn_ga_run returns TN_GA_STOPPED; running again continues */
static volatile sig_atomic_t stop_flag;

static int raise_stop(const tn_ga_progress *p, void *user)
{
    (void)user;
    if (p->generation == 5)
        stop_flag = 1;
    return 0;
}

static void test_stop_flag(void **state)
{
    tn_ga_problem pb = problem(sphere, NULL);
    tn_ga_params p;
    tn_ga_run_opts o;
    tn_error err;
    tn_ga *ga, *gb;
    snapshot a, b;
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 20;
    ga = make(&pb, &p);
    memset(&o, 0, sizeof o);
    o.checkpoint = tmp_path("stop.ckpt");
    o.stop = &stop_flag;
    o.callback = raise_stop;
    stop_flag = 0;
    assert_int_equal(tn_ga_run(ga, &o, &err), TN_GA_STOPPED);
    assert_int_equal(err.code, TN_OK);
    assert_int_equal(tn_ga_generation(ga), 5);
    /* the checkpoint holds exactly the in-memory state */
    gb = make(&pb, &p);
    assert_int_equal(tn_ga_load(gb, o.checkpoint, &err), TN_OK);
    snap(ga, &a);
    snap(gb, &b);
    assert_memory_equal(&a, &b, sizeof a);
    tn_ga_free(gb);
    /* continue in the same GA */
    stop_flag = 0;
    o.callback = NULL;
    assert_int_equal(tn_ga_run(ga, &o, &err), TN_OK);
    assert_int_equal(tn_ga_generation(ga), 20);
    tn_ga_free(ga);
}

/* ---- bad checkpoints are refused with a clear message and change nothing ---- */

static void expect_refused(tn_ga *ga, const char *path, tn_status code, const char *words)
{
    snapshot before, after;
    tn_error err;
    snap(ga, &before);
    assert_int_equal(tn_ga_load(ga, path, &err), code);
    if (!strstr(err.message, words))
        fail_msg("message '%s' lacks '%s'", err.message, words);
    assert_string_equal(err.file, path);
    snap(ga, &after);
    assert_memory_equal(&before, &after, sizeof before);
}

static void test_bad_checkpoints(void **state)
{
    tn_ga_problem pb = problem(sphere, NULL), other;
    tn_ga_params p, q;
    tn_ga *ga, *gx;
    static char buf[1 << 16], mod[1 << 16];
    const char *good = tmp_path("a.ckpt"), *bad = tmp_path("bad.ckpt");
    long n, i;
    tn_error err;
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 12;
    /* a good checkpoint at generation 12 */
    ga = make(&pb, &p);
    run(ga, NULL, good);
    tn_ga_free(ga);
    n = read_file(good, buf, sizeof buf);
    assert_true(n > 100 && n < (long)sizeof buf);

    /* the victim: a GA at generation 3, whose state must survive every refusal */
    p.generations = 3;
    ga = make(&pb, &p);
    run(ga, NULL, NULL);

    /* truncated: at several places, including inside the checksum line */
    for (i = 1; i < 6; i++) {
        long cut = n * i / 6;
        write_file(bad, buf, cut);
        expect_refused(ga, bad, TN_ERR_PARSE, "truncated");
    }
    write_file(bad, buf, n - 3);
    expect_refused(ga, bad, TN_ERR_PARSE, "truncated");
    write_file(bad, buf, 0);
    expect_refused(ga, bad, TN_ERR_PARSE, "empty");

    /* one flipped byte: in a gene, in the header, in the checksum itself */
    {
        long where[3];
        int k;
        where[0] = n / 2;
        where[1] = 5;
        where[2] = n - 4;
        for (k = 0; k < 3; k++) {
            memcpy(mod, buf, (size_t)n);
            mod[where[k]] ^= 0x01;
            write_file(bad, mod, n);
            expect_refused(ga, bad, TN_ERR_PARSE, "corrupt");
        }
    }

    /* a file from another problem: other fingerprint */
    other = pb;
    other.fingerprint ^= 1;
    gx = make(&other, &p);
    expect_refused(gx, good, TN_ERR_SCHEMA, "another problem");
    tn_ga_free(gx);

    /* other bounds with the same fingerprint */
    {
        double lo2[N];
        for (i = 0; i < N; i++)
            lo2[i] = -5.0;
        other = pb;
        other.lo = lo2;
        gx = make(&other, &p);
        run(gx, NULL, NULL);
        expect_refused(gx, good, TN_ERR_SCHEMA, "bounds");
        tn_ga_free(gx);
    }

    /* other search parameters: seed, population, crossover */
    q = p;
    q.seed = 99;
    gx = make(&pb, &q);
    expect_refused(gx, good, TN_ERR_ARG, "seed 1, this run has 99");
    tn_ga_free(gx);
    q = p;
    q.population = 31;
    gx = make(&pb, &q);
    expect_refused(gx, good, TN_ERR_ARG, "population 30, this run has 31");
    tn_ga_free(gx);
    q = p;
    q.sbx_eta = 10;
    gx = make(&pb, &q);
    expect_refused(gx, good, TN_ERR_ARG, "sbx_eta");
    tn_ga_free(gx);

    /* another format version, with a valid checksum: refused for the version */
    {
        char *nl = strstr(buf, "\nchecksum ");
        long body;
        char line[64];
        assert_non_null(nl);
        body = (long)(nl - buf) + 1;
        memcpy(mod, buf, (size_t)body);
        mod[strlen("tentou-ga-checkpoint ")] = '7';
        snprintf(line, sizeof line, "checksum %016llx\n",
                 (unsigned long long)tn_ga_hash(TN_GA_HASH_INIT, mod, (size_t)body));
        memcpy(mod + body, line, strlen(line));
        write_file(bad, mod, body + (long)strlen(line));
        expect_refused(ga, bad, TN_ERR_SCHEMA, "version 7");
    }

    /* a missing file */
    expect_refused(ga, tmp_path("none.ckpt"), TN_ERR_IO, "cannot open");

    /* and the good one still loads, restoring generation 12 */
    assert_int_equal(tn_ga_load(ga, good, &err), TN_OK);
    assert_int_equal(tn_ga_generation(ga), 12);
    tn_ga_free(ga);
}

/* ---- bad parameters ---- */

static tn_status save_ga(const char *path, void *ga, tn_error *err)
{
    return tn_ga_save(ga, path, err);
}

/* tn_ga_save is atomic: a save that fails half-way leaves the old checkpoint and no temporary
 * beside it; a good one replaces it with a checkpoint that loads (writes.h). */
static void test_save_is_atomic(void **state)
{
    tn_ga_problem pb = problem(sphere, NULL);
    tn_ga_params p;
    tn_ga *ga;
    char *text;
    (void)state;
    tn_ga_params_default(&p);
    p.generations = 2;
    ga = make(&pb, &p);
    run(ga, NULL, NULL);
    text = tt_check_atomic_writer(save_ga, ga);
    assert_true(strncmp(text, "tentou-ga-checkpoint ", 21) == 0);
    assert_non_null(strstr(text, "\nchecksum "));
    free(text);
    tn_ga_free(ga);
}

static void expect_bad(const tn_ga_problem *pb, const tn_ga_params *p, const char *words)
{
    tn_ga *ga = (tn_ga *)1;
    tn_error err;
    assert_int_equal(tn_ga_new(&ga, pb, p, &err), TN_ERR_ARG);
    assert_null(ga);
    assert_int_equal(err.code, TN_ERR_ARG);
    if (!strstr(err.message, words))
        fail_msg("message '%s' lacks '%s'", err.message, words);
}

/* A child bit for bit equal to a parent takes the parent's fitness instead of a call: every
 * individual's fitness is still exactly the fitness of its genes, the calls plus the inherited
 * ones are the evaluations counted, and with the default rates some children do inherit. */
typedef struct calls {
    long n;
} calls;

static double sphere_counted(const double *x, int n, void *user, int worker)
{
    ((calls *)user)->n++; /* one thread */
    return sphere(x, n, NULL, worker);
}

static int sum_inherited(const tn_ga_progress *p, void *user)
{
    long *sum = user;
    assert_true(p->inherited >= 0 && p->inherited <= p->new_evaluations);
    *sum += p->inherited;
    return 0;
}

static void test_inherited_fitness(void **state)
{
    calls c = {0};
    long inherited = 0;
    tn_ga_problem pb = problem(sphere_counted, &c);
    tn_ga_params p;
    tn_ga_run_opts o;
    tn_ga *ga;
    double x[N];
    int i;
    (void)state;
    tn_ga_params_default(&p);
    p.population = 20;
    p.generations = 40;
    p.seed = 5;
    p.threads = 1;
    memset(&o, 0, sizeof o);
    o.callback = sum_inherited;
    o.callback_user = &inherited;
    assert_int_equal(tn_ga_new(&ga, &pb, &p, NULL), TN_OK);
    assert_int_equal(tn_ga_run(ga, &o, NULL), TN_OK);
    printf("    %ld of %ld children took a parent's fitness\n", inherited,
           tn_ga_evaluations(ga) - p.population);
    assert_true(inherited > 0);
    assert_int_equal(c.n + inherited, tn_ga_evaluations(ga));
    assert_int_equal(tn_ga_evaluations(ga), 20 + 40 * 19);
    for (i = 0; i < p.population; i++) {
        double f = tn_ga_individual(ga, i, x), again = sphere(x, N, NULL, 0);
        assert_memory_equal(&f, &again, sizeof f);
    }
    tn_ga_free(ga);
}

static void test_bad_params(void **state)
{
    tn_ga_problem pb = problem(sphere, NULL), b;
    tn_ga_params p, q;
    double lo[N], hi[N];
    unsigned char lg[N];
    (void)state;
    tn_ga_params_default(&p);
    /* the documented defaults */
    assert_int_equal(p.population, 30);
    assert_int_equal(p.generations, 500);
    assert_int_equal(p.tournament, 2);
    assert_int_equal(p.crossover, TN_GA_SBX);
    assert_true(p.sbx_eta == 15.0 && p.blx_alpha == 0.5 && p.crossover_prob == 0.9);
    assert_true(p.mutation_eta == 20.0 && p.mutation_prob < 0.0);
    assert_int_equal(p.elites, 1);

    q = p; q.population = 1; expect_bad(&pb, &q, "population 1");
    q = p; q.generations = -1; expect_bad(&pb, &q, "generations -1");
    q = p; q.tournament = 0; expect_bad(&pb, &q, "tournament size 0");
    q = p; q.tournament = 31; expect_bad(&pb, &q, "tournament size 31");
    q = p; q.crossover = 2; expect_bad(&pb, &q, "unknown crossover 2");
    q = p; q.sbx_eta = 0; expect_bad(&pb, &q, "SBX eta");
    q = p; q.blx_alpha = -0.1; expect_bad(&pb, &q, "BLX alpha");
    q = p; q.crossover_prob = 1.5; expect_bad(&pb, &q, "crossover probability 1.5");
    q = p; q.crossover_prob = NAN; expect_bad(&pb, &q, "crossover probability");
    q = p; q.mutation_eta = -1; expect_bad(&pb, &q, "mutation eta");
    q = p; q.mutation_prob = 2; expect_bad(&pb, &q, "mutation probability 2");
    q = p; q.elites = 30; expect_bad(&pb, &q, "elites 30");
    q = p; q.elites = -1; expect_bad(&pb, &q, "elites -1");
    q = p; q.threads = -2; expect_bad(&pb, &q, "thread count -2");

    memcpy(lo, lo10, sizeof lo);
    memcpy(hi, hi10, sizeof hi);
    b = pb; b.lo = lo; b.hi = hi;
    lo[4] = 6.0;
    expect_bad(&b, &p, "gene 4 has lower bound 6 above upper bound 5.12");
    lo[4] = -5.12;
    hi[2] = INFINITY;
    expect_bad(&b, &p, "gene 2 has a non-finite bound");
    hi[2] = 5.12;
    memset(lg, 0, sizeof lg);
    lg[7] = 1;
    b.log_scale = lg;
    expect_bad(&b, &p, "gene 7 is log-scale");
    b = pb; b.ngene = 0; expect_bad(&b, &p, "gene count 0");
    b = pb; b.fitness = NULL; expect_bad(&b, &p, "fitness");
    b = pb; b.lo = NULL; expect_bad(&b, &p, "bounds");
    expect_bad(NULL, &p, "required");

    /* a fixed gene (lo == hi) is allowed and stays fixed */
    {
        tn_ga *ga;
        double x[N];
        memcpy(lo, lo10, sizeof lo);
        memcpy(hi, hi10, sizeof hi);
        lo[3] = hi[3] = 1.25;
        b = pb; b.lo = lo; b.hi = hi;
        q = p; q.generations = 10;
        ga = make(&b, &q);
        run(ga, NULL, NULL);
        tn_ga_best(ga, x);
        assert_true(x[3] == 1.25);
        tn_ga_free(ga);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rng_streams),
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_rastrigin),
        cmocka_unit_test(test_nonfinite_fitness),
        cmocka_unit_test(test_log_scale),
        cmocka_unit_test(test_threads_identical),
        cmocka_unit_test(test_resume_identical),
        cmocka_unit_test(test_stop_flag),
        cmocka_unit_test(test_bad_checkpoints),
        cmocka_unit_test(test_save_is_atomic),
        cmocka_unit_test(test_bad_params),
        cmocka_unit_test(test_initial_spread),
        cmocka_unit_test(test_shared_search),
        cmocka_unit_test(test_inherited_fitness),
    };
    return cmocka_run_group_tests(tests, setup_dir, teardown_dir);
}
