/* A sweep shared by several processes (tn_sweep_share): what they tell each other. The library
 * knows only the share's broadcast and gather; the tentou program gives MPI's (tools/mpi.c).
 *
 * A process other than the leader runs its falls into its scratch folder, then sends, per
 * fall, every file the fall made there -- its IMU file, its folder of extra outputs, its row
 * last -- as (path, size, bytes); the leader writes them into the sweep's folder with the
 * same atomic writer as its own, the row last, so a row on disk still means its fall is
 * whole. Nothing else is sent but statuses, the falls left and the stop. */
#include "sweep.h"

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* what every process says at the end of a window, before its files */
typedef struct report {
    int32_t status;
    int32_t pad;
    int64_t failed; /* its non-finite falls so far */
    tn_error err;
} report;

/* the leader's word to all: go on, stop, or fail with err */
typedef struct verdict {
    int32_t status;
    int32_t stop;
    tn_error err;
} verdict;

typedef struct buffer {
    char *p;
    size_t n, cap;
    int oom;
} buffer;

/* room for n more bytes at b->p + b->n (b->oom set when there is none) */
static char *reserve(buffer *b, size_t n)
{
    if (b->oom)
        return NULL;
    if (b->n + n > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        char *p;
        while (cap < b->n + n)
            cap *= 2;
        if (!(p = realloc(b->p, cap))) {
            b->oom = 1;
            return NULL;
        }
        b->p = p;
        b->cap = cap;
    }
    return b->p + b->n;
}

static void put(buffer *b, const void *data, size_t n)
{
    char *at = reserve(b, n);
    if (at) {
        memcpy(at, data, n);
        b->n += n;
    }
}

/* appends out/rel as (path length, path, size, bytes) and removes it; nothing when absent */
static void pack_file(buffer *b, const char *out, const char *rel)
{
    char path[TN_PATH_MAX + 300], *at;
    uint32_t len = (uint32_t)strlen(rel);
    uint64_t size;
    FILE *f;
    long n = -1;
    snprintf(path, sizeof path, "%s/%s", out, rel);
    if (!(f = fopen(path, "rb")))
        return;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0)
        b->oom = 1; /* unreadable: the window fails */
    size = (uint64_t)(n < 0 ? 0 : n);
    put(b, &len, sizeof len);
    put(b, rel, len);
    put(b, &size, sizeof size);
    if ((at = reserve(b, (size_t)size)) && fread(at, 1, (size_t)size, f) == (size_t)size)
        b->n += (size_t)size;
    else
        b->oom = 1;
    fclose(f);
    remove(path);
}

/* fall i's files in out: the IMU file, the files of its folder, its row last */
static void pack_fall(buffer *b, const tn_study *st, const char *out, long i)
{
    char rel[TN_PATH_MAX + 64], folder[TN_PATH_MAX + 64];
    DIR *d;
    struct dirent *e;
    if (st->has_imu) {
        snprintf(rel, sizeof rel, "imu/%06ld.csv", i);
        pack_file(b, out, rel);
    }
    snprintf(folder, sizeof folder, "%s/falls/%06ld", out, i);
    if ((d = opendir(folder))) {
        while ((e = readdir(d)))
            if (e->d_name[0] != '.') {
                snprintf(rel, sizeof rel, "falls/%06ld/%s", i, e->d_name);
                pack_file(b, out, rel);
            }
        closedir(d);
        rmdir(folder);
    }
    snprintf(rel, sizeof rel, "rows/%06ld.csv", i);
    pack_file(b, out, rel);
}

/* writes one sent file into dir (its fall's folder made first) */
static tn_status write_file(const char *dir, const char *rel, uint32_t len, const char *data,
                            uint64_t size, tn_error *err)
{
    char path[TN_PATH_MAX + 300];
    tn_atomic_file af;
    tn_status e;
    const char *slash;
    if (len == 0 || len > TN_PATH_MAX || memchr(rel, '\0', len) || strstr(rel, ".."))
        return tn_error_set(err, TN_ERR_IO, dir, 0, 0, "a process sent a bad file name");
    snprintf(path, sizeof path, "%s/%.*s", dir, (int)len, rel);
    if (!strncmp(rel, "falls/", 6) && (slash = memchr(rel + 6, '/', len - 6))) {
        char folder[TN_PATH_MAX + 300];
        snprintf(folder, sizeof folder, "%s/%.*s", dir, (int)(slash - rel), rel);
        if (mkdir(folder, 0777) != 0 && errno != EEXIST)
            return tn_error_set(err, TN_ERR_IO, folder, 0, 0, "cannot create the folder: %s",
                                strerror(errno));
    }
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    af.no_sync = 1; /* as the leader's own falls' files (fall.c, dataset.c) */
    if (size > 0)
        fwrite(data, 1, (size_t)size, af.fp);
    return tn_atomic_commit(&af, err);
}

/* the files of one process's part: (len, path, size, bytes) until the end */
static tn_status write_files(const char *dir, const char *p, size_t n, tn_error *err)
{
    size_t at = 0;
    tn_status e;
    while (at < n) {
        uint32_t len;
        uint64_t size;
        const char *rel;
        if (n - at < sizeof len)
            break;
        memcpy(&len, p + at, sizeof len);
        at += sizeof len;
        if (n - at < (size_t)len + sizeof size)
            break;
        rel = p + at;
        at += len;
        memcpy(&size, p + at, sizeof size);
        at += sizeof size;
        if (n - at < size)
            break;
        if ((e = write_file(dir, rel, len, p + at, size, err)))
            return e;
        at += (size_t)size;
    }
    if (at != n)
        return tn_error_set(err, TN_ERR_IO, dir, 0, 0, "a process sent a cut file");
    return TN_OK;
}

/* the leader's verdict (status, stop, err) to every process */
static tn_status decide(const tn_sweep_share *sh, tn_status e, int *stop, tn_error *err)
{
    verdict v;
    memset(&v, 0, sizeof v);
    v.status = (int32_t)e;
    v.stop = stop && *stop;
    if (e)
        v.err = *err;
    sh->broadcast(&v, sizeof v, sh->user);
    if (stop)
        *stop = v.stop;
    if (v.status)
        *err = v.err;
    return (tn_status)v.status;
}

/* this process's report and files (b) to the leader; there the first failure in index order
 * and the sum of the non-finite falls (*failed); elsewhere e as given. sizes: count entries. */
static tn_status gather(const tn_sweep_share *sh, buffer *b, const char *dir, tn_status e,
                        tn_error *err, size_t *sizes, long *failed)
{
    size_t at = 0, n = b->n;
    const char *data = b->p;
    char *all = NULL;
    report r;
    int k;
    if (b->oom || !b->p) { /* still take part in the gather, with a report saying why not */
        memset(&r, 0, sizeof r);
        r.status = tn_error_set(&r.err, TN_ERR_NOMEM, dir, 0, 0,
                                "out of memory for a window's files");
        data = (const char *)&r;
        n = sizeof r;
    }
    if (sh->gather(data, n, &all, sizes, sh->user) && !e)
        e = tn_error_set(err, TN_ERR_IO, dir, 0, 0, "a window's files are too large to send");
    if (sh->index != 0 || !all)
        return e;
    *failed = 0;
    for (k = 0; k < sh->count; at += sizes[k], k++) {
        if (sizes[k] < sizeof r) {
            if (!e)
                e = tn_error_set(err, TN_ERR_IO, dir, 0, 0, "process %d sent no report", k);
            continue;
        }
        memcpy(&r, all + at, sizeof r);
        *failed += (long)r.failed;
        if (r.status && !e) {
            e = (tn_status)r.status;
            *err = r.err;
        }
        if (k > 0 && !e)
            e = write_files(dir, all + at + sizeof r, sizes[k] - sizeof r, err);
    }
    free(all);
    return e;
}

/* a buffer holding this process's report: status, err, its non-finite falls */
static void begin(buffer *b, tn_status e, const tn_error *err, long failed)
{
    report r;
    memset(&r, 0, sizeof r);
    r.status = (int32_t)e;
    r.failed = failed;
    if (e)
        r.err = *err;
    put(b, &r, sizeof r);
}

tn_status tnl_share_start(const tn_sweep_share *sh, tn_status e, tn_error *err, size_t *sizes,
                          long *todo, long *n, long *window)
{
    buffer b = {NULL, 0, 0, 0};
    long left[2], failed = 0;
    begin(&b, e, err, 0);
    e = gather(sh, &b, "", e, err, sizes, &failed);
    free(b.p);
    if ((e = decide(sh, e, NULL, err)))
        return e;
    left[0] = *n;
    left[1] = *window;
    sh->broadcast(left, sizeof left, sh->user);
    *n = left[0];
    *window = left[1];
    if (*n > 0)
        sh->broadcast(todo, sizeof *todo * (size_t)*n, sh->user);
    return TN_OK;
}

tn_status tnl_share_window(const tn_sweep_share *sh, const tn_study *st, const char *dir,
                           const char *out, const long *mine, long nmine, tn_status e,
                           tn_error *err, size_t *sizes, long *failed)
{
    buffer b = {NULL, 0, 0, 0};
    long j;
    begin(&b, e, err, *failed);
    if (sh->index > 0)
        for (j = 0; j < nmine; j++)
            pack_fall(&b, st, out, mine[j]);
    e = gather(sh, &b, dir, e, err, sizes, failed);
    free(b.p);
    return e;
}

tn_status tnl_share_verdict(const tn_sweep_share *sh, tn_status e, int *stop, tn_error *err)
{
    return decide(sh, e, stop, err);
}
