/* tentou batch --shared [--threads N] LIST
 * The list's evolve runs at once, each GA in a thread of its own, all evaluated by one set of
 * worker lanes (tn_fitness_shared): a lane whose fall ends takes the next genome of whichever
 * run has one waiting, so no core idles at a generation's end or once a run is done. Each run
 * is set up, recorded generation by generation and finished by the code of `tentou evolve`
 * (cmd_evolve.h), and so writes what its line run alone writes. Every line is checked -- an
 * evolve, its options, its scenario alike the first line's but for the range table, its
 * checkpoint -- before anything is written. */
#include "batch.h"
#include "cmd_evolve.h"
#include "progress.h"

#include <limits.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define BATCH "tentou batch"

typedef struct member {
    tnt_batch_run line;
    tnt_evolve_run run;
    struct group *g;
    int k;       /* its scenario in its evaluator */
    int log;     /* its log's descriptor, -1: none */
    FILE *out;   /* its progress lines, into the log; NULL: none */
    int opened;  /* its folder is ready and its GA may run */
    int total;   /* generations it evaluates from here */
    int at;      /* generations evaluated so far */
    int gen;     /* the last generation done (-1: none) */
    int done;    /* its GA returned */
    int rc;      /* what tn_ga_run returned */
    tn_error err;
    pthread_t thread;
    char folder[PATH_MAX]; /* its output folder, absolute */
} member;

typedef struct group { /* every run's progress, shown as one */
    pthread_mutex_t lock;
    member *m;
    int n, done, total, runs_done;
    long evaluations;
    double t0;
    tnt_progress progress;
} group;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* the error of a line, as the list's "LIST:line: error: ..."; returns 1 */
static int line_error(const char *path, int line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int line_error(const char *path, int line, const char *fmt, ...)
{
    tn_error err;
    va_list ap;
    tn_error_set(&err, TN_ERR_ARG, path, line, 0, "%s", "");
    va_start(ap, fmt);
    vsnprintf(err.message, sizeof err.message, fmt, ap);
    va_end(ap);
    return tnt_fail(BATCH, &err);
}

/* the generation every unfinished run has done (every run's last when all are) */
static int level(const group *g)
{
    int i, lo = INT_MAX, hi = 0;
    for (i = 0; i < g->n; i++) {
        const member *m = &g->m[i];
        if (!m->opened)
            continue;
        if (m->run.params.generations > hi)
            hi = m->run.params.generations;
        if (!m->done && m->gen < lo)
            lo = m->gen;
    }
    return lo == INT_MAX ? hi : lo;
}

static void show(group *g)
{
    tnt_progress_runs(&g->progress, g->done, g->total, level(g), g->runs_done, g->n,
                      g->evaluations, now() - g->t0);
}

/* a GA's generation: the run's own work (tentou evolve's), then the display of all */
static int on_generation(const tn_ga_progress *p, void *user)
{
    member *m = user;
    group *g = m->g;
    int failed = tnt_evolve_generation(&m->run, p);
    pthread_mutex_lock(&g->lock);
    m->at++;
    m->gen = p->generation;
    g->done++;
    g->evaluations += p->new_evaluations;
    show(g);
    pthread_mutex_unlock(&g->lock);
    return failed;
}

static void *member_main(void *arg)
{
    member *m = arg;
    group *g = m->g;
    tn_ga_run_opts o;
    memset(&o, 0, sizeof o);
    o.stop = &tnt_evolve_stop;
    o.callback = on_generation;
    o.callback_user = m;
    tn_error_clear(&m->err);
    m->rc = tn_ga_run(m->run.ga, &o, &m->err);
    pthread_mutex_lock(&g->lock);
    m->done = 1;
    g->runs_done++;
    if (m->rc == TN_OK)
        show(g);
    else
        g->total -= m->total - m->at; /* stopped or failed: the rest is not to come */
    pthread_mutex_unlock(&g->lock);
    return NULL;
}

/* ---- the checks, before anything is written ---- */

/* whether the scenarios of a and b may share lanes (tn_fitness_shared_new's rule) */
static int alike(const tn_scenario *a, const tn_scenario *b)
{
    const tn_scenario *both[2] = {a, b};
    tn_fitness_shared *f = NULL;
    tn_error err;
    tn_status st = tn_fitness_shared_new(&f, both, 2, 1, 1, &err);
    tn_fitness_shared_free(f);
    return st == TN_OK;
}

/* the output folder as an absolute path, for comparing the lines' */
static void folder_of(const char *dir, char *out, size_t size)
{
    char cwd[PATH_MAX], joined[2 * PATH_MAX];
    if (dir[0] != '/' && getcwd(cwd, sizeof cwd))
        snprintf(joined, sizeof joined, "%s/%s/", cwd, dir);
    else
        snprintf(joined, sizeof joined, "%s/", dir);
    tnt_clean_path(joined, out, size);
}

/* every line an evolve that prepares (options, scenario, folder), alike the first one and
 * with a folder of its own; the number of bad lines */
static int check_lines(const char *path, const tnt_batch_entry *list, member *m, int n)
{
    int i, j, bad = 0, rc;
    tn_error err;
    for (i = 0; i < n; i++) {
        tnt_batch_run *r = &m[i].line;
        tnt_batch_parse_line(path, list[i].line, list[i].text, r, &err); /* read_list's */
        if (strcmp(r->argv[0], "evolve")) {
            bad += line_error(path, r->line, "'%s' is not an evolve line: --shared runs GAs "
                              "only (run the list without it)", r->argv[0]);
            continue;
        }
        if ((rc = tnt_evolve_prepare(&m[i].run, r->argc, r->argv)) >= 0) {
            bad += line_error(path, r->line, "%s", rc == 0 ? "the line asks for --help" :
                              "the evolve line cannot run (above)");
            continue;
        }
        folder_of(m[i].run.o.dir, m[i].folder, sizeof m[i].folder);
        for (j = 0; j < i; j++)
            if (m[j].run.sc && !strcmp(m[i].folder, m[j].folder)) {
                bad += line_error(path, r->line, "its output folder %s is line %d's too",
                                  m[i].run.o.dir, m[j].line.line);
                break;
            }
        if (j < i)
            continue;
        if (i > 0 && m[0].run.sc && !alike(m[0].run.sc, m[i].run.sc))
            bad += line_error(path, r->line, "its scenario differs from line %d's in more than "
                              "the range table: runs share lanes only over one body, floor, "
                              "push, control and episode (%s, %s)", m[0].line.line,
                              m[i].run.sc->path, m[0].run.sc->path);
    }
    return bad;
}

/* ---- a group of at most TN_FITNESS_SHARED_MAX runs on one evaluator ---- */

/* the runs of group j of a list of n: from j * TN_FITNESS_SHARED_MAX, this many */
static int group_size(int n, int j)
{
    int left = n - j * TN_FITNESS_SHARED_MAX;
    return left < TN_FITNESS_SHARED_MAX ? left : TN_FITNESS_SHARED_MAX;
}

/* the evaluator of m[0..n-1] and their GAs, checkpoints loaded (nothing written yet) */
static int new_group(const char *path, member *m, int n, int threads, tn_fitness_shared **f)
{
    const tn_scenario *sc[TN_FITNESS_SHARED_MAX];
    long pop = 0;
    int i, bad = 0;
    tn_error err;
    for (i = 0; i < n; i++) {
        sc[i] = m[i].run.sc;
        pop += m[i].run.params.population;
    }
    threads = tnt_workers(threads, pop); /* more than a generation of every run: idle */
    tn_error_clear(&err);
    if (tn_fitness_shared_new(f, sc, n, threads, 8, &err) != TN_OK)
        return tnt_fail(BATCH, &err);
    for (i = 0; i < n; i++) {
        tn_ga_problem pb;
        member *mb = &m[i];
        mb->k = i;
        mb->run.threads = threads;
        mb->run.params.threads = 1; /* the GA's own thread only waits for the workers */
        /* the fingerprint of the scenario alone, as tentou evolve's: the checkpoint checks
         * the parameters, and a run resumes on either path */
        if (tn_fitness_shared_problem(*f, i, NULL, &pb, &err) != TN_OK) {
            bad += tnt_fail(BATCH, &err);
        } else if (tnt_evolve_new_ga(&mb->run, &pb) != 0 || tnt_evolve_check(&mb->run) != 0) {
            bad += line_error(path, mb->line.line, "the evolve line cannot run (above)");
        }
    }
    return bad;
}

/* readies each run's folder, with its output in its log; the runs that cannot start are not
 * opened (their status kept in *status) */
static void open_runs(member *m, int n, tn_fitness_shared *f, int *status)
{
    int i, saved[2];
    for (i = 0; i < n; i++) {
        member *mb = &m[i];
        int ok;
        printf("batch: line %d: %s%s%s\n", mb->line.line, mb->line.argv[0],
               mb->line.log ? " -> " : "", mb->line.log ? mb->line.log : "");
        fflush(stdout);
        if (mb->line.log && (mb->log = tnt_batch_open_log(&mb->line)) < 0) {
            *status = *status ? *status : 1;
            continue;
        }
        if (mb->log >= 0 && !(mb->out = fdopen(dup(mb->log), "w"))) {
            tnt_failf(BATCH, mb->line.log, "cannot write the run's log");
            *status = *status ? *status : 1;
            continue;
        }
        tnt_batch_redirect(mb->log, saved);
        ok = tnt_evolve_open(&mb->run, mb->out) == 0;
        if (ok)
            fprintf(stderr, "evolve: on %d shared worker%s (tentou batch --shared), each "
                            "evaluating %s\n", mb->run.threads, mb->run.threads > 1 ? "s" : "",
                    tn_fitness_shared_path(f));
        tnt_batch_restore(saved);
        if (!ok) {
            *status = *status ? *status : 1;
            continue;
        }
        mb->opened = 1;
        mb->at = 0;
        mb->gen = tn_ga_generation(mb->run.ga);
        mb->total = mb->run.params.generations - (mb->run.resumed ?
                                                  tn_ga_generation(mb->run.ga) : -1);
        if (mb->total < 0)
            mb->total = 0;
    }
}

/* runs the opened GAs to their ends, then finishes each run (its results, or what stopped
 * it); the first non-zero status in *status */
static void run_group(group *g, int *status)
{
    int i, saved[2];
    g->total = g->done = g->runs_done = 0;
    g->evaluations = 0;
    g->t0 = now();
    g->progress.shown = 0;
    g->progress.next_line = 0.0;
    for (i = 0; i < g->n; i++)
        g->total += g->m[i].opened ? g->m[i].total : 0;
    for (i = 0; i < g->n; i++) {
        member *mb = &g->m[i];
        if (!mb->opened)
            continue;
        mb->g = g;
        if (pthread_create(&mb->thread, NULL, member_main, mb) != 0) {
            tnt_failf(BATCH, NULL, "cannot start the GA of line %d", mb->line.line);
            mb->opened = 0;
            *status = *status ? *status : 1;
        }
    }
    for (i = 0; i < g->n; i++)
        if (g->m[i].opened)
            pthread_join(g->m[i].thread, NULL);
    tnt_progress_finish(&g->progress);
    for (i = 0; i < g->n; i++) {
        member *mb = &g->m[i];
        int st;
        if (!mb->opened)
            continue;
        tnt_batch_redirect(mb->log, saved);
        st = tnt_evolve_end(&mb->run, mb->rc, &mb->err);
        tnt_batch_restore(saved);
        if (st)
            fprintf(stderr, "batch: line %d (evolve) ended with status %d\n", mb->line.line,
                    st);
        if (st && !*status)
            *status = st;
    }
}

static void close_member(member *m)
{
    if (m->out)
        fclose(m->out);
    if (m->log >= 0)
        close(m->log);
    m->out = NULL;
    m->log = -1;
    tnt_evolve_free(&m->run);
}

int tnt_batch_shared(const char *path, const tnt_batch_entry *list, int n, int threads)
{
    int ngroup = (n + TN_FITNESS_SHARED_MAX - 1) / TN_FITNESS_SHARED_MAX, i, j, status = 0;
    tn_fitness_shared **f = calloc((size_t)ngroup, sizeof *f);
    member *m = calloc((size_t)n, sizeof *m);
    group g;
    if (!m || !f) {
        free(f);
        free(m);
        return tnt_failf(BATCH, path, "out of memory");
    }
    for (i = 0; i < n; i++)
        m[i].log = -1;
    memset(&g, 0, sizeof g);
    pthread_mutex_init(&g.lock, NULL);
    tnt_progress_init(&g.progress, stderr, NULL);
    /* every line checked, every evaluator and GA made, before any folder is touched */
    if (check_lines(path, list, m, n) > 0) {
        status = 1;
        goto out;
    }
    for (j = 0; j < ngroup; j++) {
        if (new_group(path, m + j * TN_FITNESS_SHARED_MAX, group_size(n, j), threads,
                      &f[j]) > 0)
            status = 1;
    }
    if (status) {
        fprintf(stderr, "%s: note: nothing was run or written\n", BATCH);
        goto out;
    }
    printf("batch: %d evolve run%s on shared lanes (%s)%s\n", n, n > 1 ? "s" : "",
           tn_fitness_shared_path(f[0]), ngroup > 1 ? ", at most 16 at a time" : "");
    fflush(stdout);
    tnt_evolve_signals(1);
    for (j = 0; j < ngroup && !tnt_evolve_stop; j++) {
        g.m = m + j * TN_FITNESS_SHARED_MAX;
        g.n = group_size(n, j);
        open_runs(g.m, g.n, f[j], &status);
        run_group(&g, &status);
        for (i = 0; i < g.n; i++)
            close_member(&g.m[i]);
    }
    tnt_evolve_signals(0);
    if (tnt_evolve_stop) {
        if (j < ngroup)
            fprintf(stderr, "batch: stopped: the runs of lines %d and after were not started\n",
                    m[j * TN_FITNESS_SHARED_MAX].line.line);
        fprintf(stderr, "batch: stopped; every run's checkpoint is saved; a list of their "
                        "'evolve --resume DIR' lines continues them\n");
        status = tnt_evolve_stop_status();
    }
out:
    for (j = 0; j < ngroup; j++)
        tn_fitness_shared_free(f[j]);
    for (i = 0; i < n; i++)
        close_member(&m[i]);
    pthread_mutex_destroy(&g.lock);
    free(f);
    free(m);
    return status;
}
