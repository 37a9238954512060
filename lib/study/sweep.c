/* Running a study: every fall of the design over a pool of threads, each fall's row kept in
 * dir/rows/ as soon as it ends (so a killed sweep resumes where it was), the table assembled
 * in design order at the end -- the same bytes for any thread count.
 *
 * The falls still to run go in chunks. A chunk's falls are sorted by variant (body, group,
 * floor) and push link; each variant is prepared once, by one worker, and shared; then the
 * falls of a variant and link go in pieces to the workers, whose lanes run several side by
 * side (piece.c). A fall's result depends on its values alone, so neither the order nor the
 * neighbours in the lanes change a byte.
 *
 * Shared by several processes (tn_sweep_share), the falls go in windows: each process takes
 * its part of a window (the j-th fall to process j mod count) and runs it in chunks as above,
 * then the other processes send their falls' files to the leader (sweep_share.c). Alone, a
 * window is one chunk. */
#include "sweep.h"
#include "evolve/pool.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define CHUNK_PER_THREAD 128 /* falls a chunk holds per thread: progress and stops after each */

typedef struct worker {
    tnl_runner *r;
    tn_error err;
    tn_status status;  /* the first failure of this worker */
    long failed;       /* non-finite falls */
} worker;

/* a fall of a chunk by what it shares with others */
typedef struct entry {
    double key[TNL_KEY];
    int link;
    long i;
} entry;

typedef struct sweep {
    const tn_study *st;
    const tn_fall_values *fv;
    const char *dir;   /* where this process's falls go: the sweep's, or a share's scratch */
    const tn_sweep_share *sh; /* NULL: this process alone */
    long *mine;        /* this process's falls of a window */
    size_t *sizes;     /* a share's gather: sh->count entries */
    worker *w;
    tnl_variant *var;  /* nvar of them, kept from chunk to chunk */
    int nvar;
    int *prepare;      /* variants to prepare in this chunk, nprepare of them */
    long *first;       /* ... and for each, a fall of it */
    int nprepare;
    tnl_piece *piece;  /* this chunk's */
    int npiece;
    entry *entry;      /* this chunk's falls, sorted */
    long *fall;        /* their indices in that order */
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

static void prepare_job(void *ctx, int index, int worker_id)
{
    sweep *sw = ctx;
    worker *w = &sw->w[worker_id];
    if (!w->status)
        w->status = tnl_variant_prepare(sw->st, &sw->fv[sw->first[index]],
                                        &sw->var[sw->prepare[index]], &w->err);
}

static void piece_job(void *ctx, int index, int worker_id)
{
    sweep *sw = ctx;
    worker *w = &sw->w[worker_id];
    if (!w->status) /* this worker failed already: the sweep stops after the chunk */
        w->status = tnl_piece_run(&sw->piece[index], w->r, &w->failed, &w->err);
}

/* by variant key and push link (0: the same group) */
static int entry_group(const entry *a, const entry *b)
{
    int k;
    for (k = 0; k < TNL_KEY; k++)
        if (a->key[k] != b->key[k])
            return a->key[k] < b->key[k] ? -1 : 1;
    return a->link < b->link ? -1 : a->link > b->link;
}

/* by group, then in design order */
static int entry_order(const void *pa, const void *pb)
{
    const entry *a = pa, *b = pb;
    int g = entry_group(a, b);
    return g ? g : a->i < b->i ? -1 : a->i > b->i;
}

/* the variant kept for key, or a free one marked to prepare (with fall i of it); in_use
 * marks the variants this chunk holds */
static int variant_for(sweep *sw, const double *key, long i, int *in_use)
{
    int k;
    for (k = 0; k < sw->nvar; k++)
        if (sw->var[k].valid && !memcmp(sw->var[k].key, key, sizeof sw->var[k].key)) {
            in_use[k] = 1;
            return k;
        }
    for (k = 0; in_use[k]; k++) /* there are as many variants as a chunk has falls */
        ;
    in_use[k] = 1;
    sw->var[k].valid = 0;
    sw->prepare[sw->nprepare] = k;
    sw->first[sw->nprepare++] = i;
    return k;
}

/* where piece k of `pieces` starts in a group of g falls: even shares, on a multiple of the
 * lanes' width when the group has enough, so that every fill of the lanes but the last is
 * full */
static long piece_start(long g, long k, long pieces, long width)
{
    long at = g * k / pieces;
    if (k == 0 || k == pieces || g < pieces * width)
        return at;
    at = (at + width / 2) / width * width;
    return at < g ? at : g;
}

/* the chunk todo[0..n): its falls sorted, its variants found or marked to prepare, its
 * pieces: about one per thread, shared out among the variant and link groups by their size
 * (at least one each), so that the threads get even work and the lanes long runs */
static void plan_chunk(sweep *sw, const long *todo, long n, int threads, int *in_use)
{
    long a, b, k, want = threads, width = sw->st->lanes > 1 ? sw->st->lanes : 1;
    for (k = 0; k < n; k++) {
        const tn_fall_values *fv = &sw->fv[todo[k]];
        tnl_variant_key(fv, sw->entry[k].key);
        sw->entry[k].link = tn_model_link_index(&sw->st->base.model,
                                                sw->st->text[(int)fv->v[TN_VAR_PUSH_LINK]]);
        sw->entry[k].i = todo[k];
    }
    qsort(sw->entry, (size_t)n, sizeof *sw->entry, entry_order);
    memset(in_use, 0, sizeof *in_use * (size_t)sw->nvar);
    sw->nprepare = sw->npiece = 0;
    for (a = 0; a < n; a = b) {
        int v = variant_for(sw, sw->entry[a].key, sw->entry[a].i, in_use);
        long pieces;
        for (b = a; b < n && !entry_group(&sw->entry[a], &sw->entry[b]); b++)
            sw->fall[b] = sw->entry[b].i;
        pieces = ((b - a) * want + n / 2) / n; /* its share, rounded */
        pieces = pieces < 1 ? 1 : pieces > b - a ? b - a : pieces;
        for (k = 0; k < pieces; k++) { /* of even sizes */
            tnl_piece *p = &sw->piece[sw->npiece++];
            long from = a + piece_start(b - a, k, pieces, width);
            long to = a + piece_start(b - a, k + 1, pieces, width);
            p->st = sw->st;
            p->fv = sw->fv;
            p->dir = sw->dir;
            p->var = &sw->var[v];
            p->link = sw->entry[a].link;
            p->fall = sw->fall + from;
            p->n = (int)(to - from);
        }
    }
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

/* the first failure of any worker (TN_OK: none), and the non-finite falls so far */
static tn_status workers_status(const sweep *sw, int threads, long *failed, tn_error *err)
{
    int k;
    *failed = 0;
    for (k = 0; k < threads; k++) {
        if (sw->w[k].status) {
            *err = sw->w[k].err;
            return sw->w[k].status;
        }
        *failed += sw->w[k].failed;
    }
    return TN_OK;
}

/* the chunk falls[0..n): its variants prepared, then its pieces run; *failed the non-finite
 * falls so far. Alone (no share), cb may stop the sweep after a chunk's preparing, which can
 * take a while. */
static tn_status run_chunk(sweep *sw, tni_pool *pool, int threads, const long *falls, long n,
                           int *in_use, long *failed, tn_sweep_progress *pg, double t0,
                           tn_sweep_callback cb, void *user, int *stopped, tn_error *err)
{
    tn_status e;
    plan_chunk(sw, falls, n, threads, in_use);
    tni_pool_run(pool, sw->nprepare, prepare_job, sw);
    if ((e = workers_status(sw, threads, failed, err)))
        return e;
    if (!sw->sh && sw->nprepare && cb) {
        pg->failed = *failed;
        pg->seconds = now() - t0;
        if (cb(pg, user)) {
            *stopped = 1;
            return TN_OK;
        }
    }
    tni_pool_run(pool, sw->npiece, piece_job, sw);
    return workers_status(sw, threads, failed, err);
}

/* runs the falls in todo (n of them) in windows of `window` falls per process: this
 * process's part of each (the j-th fall of a window to process j mod count; alone, the
 * whole window) in chunks; then, shared, its files to the leader and the leader's verdict
 * to all; progress after each window */
static tn_status run_windows(sweep *sw, tni_pool *pool, int threads, long window,
                             const long *todo, long n, tn_sweep_progress *pg,
                             tn_sweep_callback cb, void *user, int *stopped, int *in_use,
                             tn_error *err)
{
    const tn_sweep_share *sh = sw->sh;
    int count = sh ? sh->count : 1, index = sh ? sh->index : 0;
    long span = window * count, at;
    double t0 = now();
    for (at = 0; at < n; at += span) {
        long size = n - at < span ? n - at : span, nmine = 0, failed = 0, c, j;
        tn_status e = TN_OK;
        int stop = 0;
        for (j = index; j < size; j += count)
            sw->mine[nmine++] = todo[at + j];
        for (c = 0; !e && c < nmine; c += sw->nvar) {
            long part = nmine - c < sw->nvar ? nmine - c : sw->nvar;
            e = run_chunk(sw, pool, threads, sw->mine + c, part, in_use, &failed, pg, t0, cb,
                          user, stopped, err);
            if (*stopped)
                return TN_OK;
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

/* the sweep's memory for threads workers and chunks of `chunk` falls */
static tn_status sweep_alloc(sweep *sw, int threads, long chunk, tn_error *err)
{
    int k;
    sw->w = calloc((size_t)threads, sizeof *sw->w);
    sw->var = calloc((size_t)chunk, sizeof *sw->var);
    sw->nvar = (int)chunk;
    sw->prepare = malloc(sizeof *sw->prepare * (size_t)chunk);
    sw->first = malloc(sizeof *sw->first * (size_t)chunk);
    sw->piece = malloc(sizeof *sw->piece * (size_t)chunk);
    sw->entry = malloc(sizeof *sw->entry * (size_t)chunk);
    sw->fall = malloc(sizeof *sw->fall * (size_t)chunk);
    if (!sw->w || !sw->var || !sw->prepare || !sw->first || !sw->piece || !sw->entry ||
        !sw->fall)
        return tn_error_set(err, TN_ERR_NOMEM, sw->st->path, 0, 0, "out of memory");
    for (k = 0; k < threads; k++)
        if (!(sw->w[k].r = tnl_runner_new(sw->st)))
            return tn_error_set(err, TN_ERR_NOMEM, sw->st->path, 0, 0, "out of memory");
    return TN_OK;
}

static void sweep_free(sweep *sw, int threads)
{
    int k;
    if (sw->w)
        for (k = 0; k < threads; k++)
            tnl_runner_free(sw->w[k].r);
    free(sw->w);
    free(sw->var);
    free(sw->prepare);
    free(sw->first);
    free(sw->piece);
    free(sw->entry);
    free(sw->fall);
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

/* a share's fields make sense (the same answer on every process of a launch) */
static tn_status check_share(const tn_sweep_share *sh, tn_error *err)
{
    if (sh->index < 0 || sh->index >= sh->count || !sh->broadcast || !sh->gather ||
        (sh->index > 0 && !sh->scratch) || sh->window < 0)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "a shared sweep needs broadcast, gather, an index in 0 .. %d (got "
                            "%d), a window of 0 or more falls and, but for the leader, a "
                            "scratch folder",
                            sh->count - 1, sh->index);
    return TN_OK;
}

tn_status tn_sweep_run(const tn_study *st, const char *dir, int threads, int resume,
                       tn_sweep_callback cb, void *user, int *stopped, tn_error *err)
{
    return tn_sweep_run_shared(st, dir, threads, resume, NULL, cb, user, stopped, err);
}

tn_status tn_sweep_run_shared(const tn_study *st, const char *dir, int threads, int resume,
                              const tn_sweep_share *share, tn_sweep_callback cb, void *user,
                              int *stopped, tn_error *err)
{
    const tn_sweep_share *sh = share && share->count > 1 ? share : NULL;
    int lead = !sh || sh->index == 0;
    const char *out = lead ? dir : sh->scratch;
    long *todo = NULL, n = 0, i, chunk, window;
    size_t room = (size_t)(st->samples > 0 ? st->samples : 1);
    int *in_use = NULL;
    tni_pool *pool = NULL;
    tn_sweep_progress pg;
    sweep sw;
    tn_status e;
    *stopped = 0;
    if (threads < 1 || threads > 256)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "threads %d outside [1, 256]", threads);
    if (sh && (e = check_share(sh, err)))
        return e;
    memset(&sw, 0, sizeof sw);
    sw.st = st;
    sw.dir = out;
    sw.sh = sh;
    chunk = CHUNK_PER_THREAD * (long)threads;
    if (chunk > st->samples)
        chunk = st->samples > 0 ? st->samples : 1;
    window = sh && sh->window > 0 ? sh->window : chunk; /* shared: the leader's, below */
    /* from here every process reaches tnl_share_start, where a failure of any one is all's */
    if (!(e = make_dirs(st, out, err)) && lead)
        e = keep_study(st, dir, resume, err);
    sw.fv = tn_study_falls(st);
    todo = malloc(sizeof *todo * room);
    sw.mine = malloc(sizeof *sw.mine * room);
    in_use = malloc(sizeof *in_use * (size_t)chunk);
    if (sh)
        sw.sizes = calloc((size_t)sh->count, sizeof *sw.sizes);
    if (!e && (!sw.fv || !todo || !sw.mine || !in_use || (sh && !sw.sizes)))
        e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
    if (!e)
        e = sweep_alloc(&sw, threads, chunk, err);
    for (i = 0; !e && lead && i < st->samples; i++) { /* the falls without a row yet */
        char row[TN_PATH_MAX + 32];
        tnl_fall_path(row, sizeof row, dir, "rows", i, ".csv");
        if (!row_done(row, i))
            todo[n++] = i;
    }
    if (!e)
        e = tni_pool_new(&pool, threads, err);
    if (sh)
        e = tnl_share_start(sh, e, err, sw.sizes, todo, &n, &window);
    if (e)
        goto out;
    memset(&pg, 0, sizeof pg);
    pg.total = st->samples;
    pg.resumed = pg.done = st->samples - n;
    if (cb && n == 0)
        cb(&pg, user);
    if ((e = run_windows(&sw, pool, threads, window, todo, n, &pg, cb, user, stopped, in_use,
                         err)) ||
        *stopped)
        goto out;
    e = lead ? assemble(st, dir, err) : TN_OK;
    if (sh) /* the table's fate is every process's */
        e = tnl_share_verdict(sh, e, NULL, err);
out:
    if (!lead)
        clear_scratch(out);
    tni_pool_free(pool);
    sweep_free(&sw, threads);
    free((void *)sw.fv);
    free(sw.mine);
    free(sw.sizes);
    free(in_use);
    free(todo);
    return e;
}
