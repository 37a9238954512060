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
    const char *dir;
    const long *todo;  /* fall indices of this batch */
    worker *w;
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

/* runs the falls in todo (n of them) in batches; progress after each */
static tn_status run_batches(sweep *sw, tni_pool *pool, int threads, const long *todo, long n,
                             tn_sweep_progress *pg, tn_sweep_callback cb, void *user,
                             int *stopped, tn_error *err)
{
    int k;
    long batch = 4L * threads, at;
    double t0 = now();
    for (at = 0; at < n; at += batch) {
        long count = n - at < batch ? n - at : batch;
        sw->todo = todo + at;
        tni_pool_run(pool, (int)count, fall_job, sw);
        pg->failed = 0;
        for (k = 0; k < threads; k++) {
            if (sw->w[k].status) {
                *err = sw->w[k].err;
                return sw->w[k].status;
            }
            pg->failed += sw->w[k].failed;
        }
        pg->done += count;
        pg->seconds = now() - t0;
        if (cb && cb(pg, user) && at + count < n) {
            *stopped = 1;
            return TN_OK;
        }
    }
    return TN_OK;
}

tn_status tn_sweep_run(const tn_study *st, const char *dir, int threads, int resume,
                       tn_sweep_callback cb, void *user, int *stopped, tn_error *err)
{
    tn_fall_values *fv = NULL;
    long *todo = NULL, n = 0, i;
    worker *w = NULL;
    tni_pool *pool = NULL;
    tn_sweep_progress pg;
    sweep sw;
    tn_status e;
    int k;
    *stopped = 0;
    if (threads < 1 || threads > 256)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "threads %d outside [1, 256]", threads);
    if ((e = make_dirs(st, dir, err)) || (e = keep_study(st, dir, resume, err)))
        return e;
    fv = tn_study_falls(st);
    todo = malloc(sizeof *todo * (size_t)st->samples);
    w = calloc((size_t)threads, sizeof *w);
    if (!fv || !todo || !w) {
        e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
        goto out;
    }
    for (k = 0; k < threads; k++)
        if (!(w[k].s = tn_state_new(&st->base.model))) {
            e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
            goto out;
        }
    for (i = 0; i < st->samples; i++) { /* the falls without a row yet */
        char row[TN_PATH_MAX + 32];
        tnl_fall_path(row, sizeof row, dir, "rows", i, ".csv");
        if (!row_done(row, i))
            todo[n++] = i;
    }
    memset(&pg, 0, sizeof pg);
    pg.total = st->samples;
    pg.resumed = pg.done = st->samples - n;
    if ((e = tni_pool_new(&pool, threads, err)))
        goto out;
    memset(&sw, 0, sizeof sw);
    sw.st = st;
    sw.fv = fv;
    sw.dir = dir;
    sw.w = w;
    if (cb && n == 0)
        cb(&pg, user);
    if ((e = run_batches(&sw, pool, threads, todo, n, &pg, cb, user, stopped, err)) || *stopped)
        goto out;
    e = assemble(st, dir, err);
out:
    tni_pool_free(pool);
    if (w)
        for (k = 0; k < threads; k++)
            tn_state_free(w[k].s);
    free(w);
    free(todo);
    free(fv);
    return e;
}
