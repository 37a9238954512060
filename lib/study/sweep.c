/* Running a study: every fall of the design over a pool of threads, each fall's row kept in
 * dir/rows/ as soon as it ends (so a killed sweep resumes where it was), the table assembled
 * in design order at the end -- the same bytes for any thread count. */
#include "sweep.h"
#include "evolve/pool.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct worker {
    tnl_variant var;
    tn_state *s;
    tnl_fall fall;
    tn_error err;
    tn_status status;  /* the first failure of this worker */
    long failed;       /* non-finite falls */
} worker;

typedef struct sweep {
    const tn_study *st;
    const tn_fall_values *fv;
    const char *dir;   /* where this process's falls go: the sweep's, or a share's scratch */
    const long *todo;  /* fall indices of this batch */
    worker *w;
    int threads;       /* this process's workers */
    const tn_sweep_share *sh; /* NULL: this process alone */
    long *mine;        /* this process's falls of a window */
    size_t *sizes;     /* a share's gather: sh->count entries */
} sweep;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static tn_status make_dir(const char *path, tn_error *err)
{
    struct stat sb;
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot create the folder: %s",
                            strerror(errno));
    if (stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "not a folder");
    return TN_OK;
}

/* a finished fall's row: one whole line starting with its index (a power cut after an
 * unsynced commit can leave an empty or cut file, which is redone) */
static int row_done(const char *path, long i)
{
    char buf[32];
    FILE *f = fopen(path, "rb");
    int ok = 0, c = 0, last = 0;
    size_t n;
    if (!f)
        return 0;
    n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    if (n > 0 && strtol(buf, NULL, 10) == i && strchr(buf, ',')) {
        while ((c = fgetc(f)) != EOF)
            last = c;
        ok = (last ? last : buf[n - 1]) == '\n';
    }
    fclose(f);
    return ok;
}

/* reads a whole file (at most 64 MiB) into a malloc'ed buffer */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && n < (64L << 20) &&
        fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)n + 1))) {
        *len = fread(buf, 1, (size_t)n, f);
        if (*len != (size_t)n) {
            free(buf);
            buf = NULL;
        }
    }
    fclose(f);
    return buf;
}

/* the temporaries a killed sweep left in folder */
static void remove_temporaries(const char *folder)
{
    DIR *d = opendir(folder);
    struct dirent *e;
    char path[TN_PATH_MAX + 300];
    if (!d)
        return;
    while ((e = readdir(d)))
        if (strstr(e->d_name, ".tmp.")) {
            snprintf(path, sizeof path, "%s/%s", folder, e->d_name);
            remove(path);
        }
    closedir(d);
}

static tn_status write_row(const sweep *sw, long i, const tnl_fall *f, tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    tn_atomic_file af;
    tn_status e;
    tnl_fall_path(path, sizeof path, sw->dir, "rows", i, ".csv");
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    af.no_sync = 1; /* a row lost to a power cut is found and redone on resume */
    tnl_dataset_row(af.fp, sw->st, i, &sw->fv[i], f);
    return tn_atomic_commit(&af, err);
}

static void fall_job(void *ctx, int index, int worker_id)
{
    sweep *sw = ctx;
    worker *w = &sw->w[worker_id];
    long i = sw->todo[index];
    tn_status e;
    if (w->status)
        return; /* this worker failed already: the sweep stops after the batch */
    e = tnl_fall_run(sw->st, i, &sw->fv[i], sw->dir, &w->var, w->s, &w->fall, &w->err);
    if (!e)
        e = write_row(sw, i, &w->fall, &w->err);
    if (!e && w->fall.status != TN_OK)
        w->failed++;
    w->status = e;
}

/* the study file kept in dir: written on a new sweep, compared on a resumed one */
static tn_status keep_study(const tn_study *st, const char *dir, int resume, tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    size_t n = 0, m = 0;
    char *mine = slurp(st->path, &n), *kept;
    tn_status e = TN_OK;
    if (!mine)
        return tn_error_set(err, TN_ERR_IO, st->path, 0, 0, "cannot read the study file");
    snprintf(path, sizeof path, "%s/study.yaml", dir);
    if ((kept = slurp(path, &m))) {
        if (!resume)
            e = tn_error_set(err, TN_ERR_ARG, dir, 0, 0,
                             "the folder holds a study already: --resume continues it, or "
                             "choose another folder");
        else if (m != n || memcmp(mine, kept, n))
            e = tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                             "the study file differs from the one this folder was made with: "
                             "cannot resume");
    } else {
        tn_atomic_file af;
        if (!(e = tn_atomic_open(&af, path, err))) {
            fwrite(mine, 1, n, af.fp);
            e = tn_atomic_commit(&af, err);
        }
    }
    free(mine);
    free(kept);
    return e;
}

/* the table: the header, then every row file in design order; and the schema beside it */
static tn_status assemble(const tn_study *st, const char *dir, tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    tn_atomic_file af;
    tn_status e;
    long i;
    snprintf(path, sizeof path, "%s/falls.csv", dir);
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    tnl_dataset_header(af.fp, st);
    for (i = 0; i < st->samples; i++) {
        char row[TN_PATH_MAX + 32];
        size_t n;
        char *text;
        tnl_fall_path(row, sizeof row, dir, "rows", i, ".csv");
        if (!(text = slurp(row, &n))) {
            tn_atomic_abort(&af);
            return tn_error_set(err, TN_ERR_IO, row, 0, 0, "cannot read the fall's row");
        }
        fwrite(text, 1, n, af.fp);
        free(text);
    }
    if ((e = tn_atomic_commit(&af, err)))
        return e;
    snprintf(path, sizeof path, "%s/falls.schema.json", dir);
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    tnl_dataset_schema(af.fp, st);
    return tn_atomic_commit(&af, err);
}

static tn_status make_dirs(const tn_study *st, const char *dir, tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    tn_status e;
    if ((e = make_dir(dir, err)))
        return e;
    snprintf(path, sizeof path, "%s/rows", dir);
    if ((e = make_dir(path, err)))
        return e;
    remove_temporaries(path);
    if (st->has_imu) {
        snprintf(path, sizeof path, "%s/imu", dir);
        if ((e = make_dir(path, err)))
            return e;
        remove_temporaries(path);
    }
    if (st->outputs) {
        snprintf(path, sizeof path, "%s/falls", dir);
        if ((e = make_dir(path, err)))
            return e;
    }
    return TN_OK;
}

/* a share's scratch folder as make_dirs found it: its falls' files went to the leader */
static void clear_scratch(const char *scratch)
{
    static const char *const subs[] = {"rows", "imu", "falls"};
    char path[TN_PATH_MAX + 32];
    size_t k;
    for (k = 0; k < sizeof subs / sizeof subs[0]; k++) {
        snprintf(path, sizeof path, "%s/%s", scratch, subs[k]);
        remove_temporaries(path);
        rmdir(path);
    }
}

/* runs the falls in todo (n of them) in windows of window x 4 falls per process, this
 * process's share of each (every one alone, every count-th shared); progress after each */
static tn_status run_batches(sweep *sw, tni_pool *pool, int window, const long *todo, long n,
                             tn_sweep_progress *pg, tn_sweep_callback cb, void *user,
                             int *stopped, tn_error *err)
{
    const tn_sweep_share *sh = sw->sh;
    int k, count = sh ? sh->count : 1, index = sh ? sh->index : 0;
    long batch = 4L * window * count, at;
    double t0 = now();
    for (at = 0; at < n; at += batch) {
        long size = n - at < batch ? n - at : batch, nmine = 0, failed = 0, j;
        tn_status e = TN_OK;
        int stop = 0;
        for (j = index; j < size; j += count)
            sw->mine[nmine++] = todo[at + j];
        sw->todo = sw->mine;
        tni_pool_run(pool, (int)nmine, fall_job, sw);
        for (k = 0; k < sw->threads; k++) {
            if (sw->w[k].status && !e) {
                e = sw->w[k].status;
                *err = sw->w[k].err;
            }
            failed += sw->w[k].failed;
        }
        if (sh)
            e = tnl_share_window(sh, sw->st, sw->dir, sw->dir, sw->mine, nmine, e, err,
                                 sw->sizes, &failed);
        if (!e) {
            pg->failed = failed;
            pg->done += size;
            pg->seconds = now() - t0;
            stop = cb && cb(pg, user) && at + size < n;
        }
        if (sh)
            e = tnl_share_verdict(sh, e, &stop, err);
        if (e)
            return e;
        if (stop) {
            *stopped = 1;
            return TN_OK;
        }
    }
    return TN_OK;
}

tn_status tn_sweep_run(const tn_study *st, const char *dir, int threads, int resume,
                       tn_sweep_callback cb, void *user, int *stopped, tn_error *err)
{
    return tn_sweep_run_shared(st, dir, threads, resume, NULL, cb, user, stopped, err);
}

/* a share's fields make sense (the same answer on every process of a launch) */
static tn_status check_share(const tn_sweep_share *sh, tn_error *err)
{
    if (sh->index < 0 || sh->index >= sh->count || !sh->broadcast || !sh->gather ||
        (sh->index > 0 && !sh->scratch))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "a shared sweep needs broadcast, gather, an index in 0 .. %d (got "
                            "%d) and, but for the leader, a scratch folder",
                            sh->count - 1, sh->index);
    return TN_OK;
}

tn_status tn_sweep_run_shared(const tn_study *st, const char *dir, int threads, int resume,
                              const tn_sweep_share *share, tn_sweep_callback cb, void *user,
                              int *stopped, tn_error *err)
{
    const tn_sweep_share *sh = share && share->count > 1 ? share : NULL;
    int lead = !sh || sh->index == 0, window = threads;
    const char *out = lead ? dir : sh->scratch;
    tn_fall_values *fv = NULL;
    long *todo = NULL, *mine = NULL, n = 0, i;
    size_t *sizes = NULL;
    worker *w = NULL;
    tni_pool *pool = NULL;
    tn_sweep_progress pg;
    sweep sw;
    tn_status e;
    int k;
    *stopped = 0;
    if (threads < 1 || threads > 256)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "threads %d outside [1, 256]", threads);
    if (sh && (e = check_share(sh, err)))
        return e;
    if (sh && !(sizes = calloc((size_t)sh->count, sizeof *sizes)))
        return tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
    /* from here every process reaches tnl_share_start, where a failure of any one is all's */
    if (!(e = make_dirs(st, out, err)) && lead)
        e = keep_study(st, dir, resume, err);
    fv = tn_study_falls(st);
    todo = malloc(sizeof *todo * (size_t)st->samples);
    mine = malloc(sizeof *mine * (size_t)st->samples);
    w = calloc((size_t)threads, sizeof *w);
    if (!e && (!fv || !todo || !mine || !w))
        e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
    for (k = 0; !e && k < threads; k++)
        if (!(w[k].s = tn_state_new(&st->base.model)))
            e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
    for (i = 0; !e && lead && i < st->samples; i++) { /* the falls without a row yet */
        char row[TN_PATH_MAX + 32];
        tnl_fall_path(row, sizeof row, dir, "rows", i, ".csv");
        if (!row_done(row, i))
            todo[n++] = i;
    }
    if (!e)
        e = tni_pool_new(&pool, threads, err);
    if (sh)
        e = tnl_share_start(sh, e, err, sizes, todo, &n, &window);
    if (e)
        goto out;
    memset(&pg, 0, sizeof pg);
    pg.total = st->samples;
    pg.resumed = pg.done = st->samples - n;
    memset(&sw, 0, sizeof sw);
    sw.st = st;
    sw.fv = fv;
    sw.dir = out;
    sw.w = w;
    sw.threads = threads;
    sw.sh = sh;
    sw.mine = mine;
    sw.sizes = sizes;
    if (cb && n == 0)
        cb(&pg, user);
    if ((e = run_batches(&sw, pool, window, todo, n, &pg, cb, user, stopped, err)) || *stopped)
        goto out;
    e = lead ? assemble(st, dir, err) : TN_OK;
    if (sh) /* the table's fate is every process's */
        e = tnl_share_verdict(sh, e, NULL, err);
out:
    if (!lead)
        clear_scratch(out);
    tni_pool_free(pool);
    if (w)
        for (k = 0; k < threads; k++)
            tn_state_free(w[k].s);
    free(w);
    free(mine);
    free(todo);
    free(fv);
    free(sizes);
    return e;
}
