/* A sweep shared by several processes (tn_sweep_share), without MPI: three in-memory
 * processes (threads, a barrier behind their broadcast and gather) run the 12-fall study
 * together, in windows of 4 falls a process each run through the chunks and lanes of
 * tn_sweep_run, and the leader's folder holds the bytes of one process alone -- the table, every
 * row and IMU file, the kept falls' files -- while the others' scratch folders end empty; a
 * failure on one process is every process's, at the start and in a window; the leader's
 * stop stops all (two processes) at the same window, and the stopped sweep resumes alone to
 * the same table.
 * About 1 s (10 s under the sanitizers). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include <dirent.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tentou.h"

#define NPROC 3
#define STUDY "test/data/study/small.yaml"

typedef struct shared {
    pthread_barrier_t barrier;
    const void *part[NPROC]; /* what each process gives a broadcast or gather */
    size_t size[NPROC];
} shared;

typedef struct process {
    shared *all;
    int index;
    const tn_study *st;
    const char *dir;
    char scratch[256];
    int count;      /* processes sharing the sweep */
    int stop_after; /* the leader's callback stops after this many windows (0: never) */
    int sabotage;   /* after the start, this process's scratch rows folder becomes a file */
    int gathers;
    int windows;
    int stopped;
    tn_status status;
    tn_error err;
} process;

static void broadcast(void *buf, size_t n, void *user)
{
    process *me = user;
    if (me->index == 0)
        me->all->part[0] = buf;
    pthread_barrier_wait(&me->all->barrier);
    if (me->index != 0)
        memcpy(buf, me->all->part[0], n);
    pthread_barrier_wait(&me->all->barrier); /* the leader's buffer is read before it changes */
}

static int gather(const void *mine, size_t n, char **all, size_t *sizes, void *user)
{
    process *me = user;
    size_t total = 0, at = 0;
    char path[300];
    FILE *f;
    int k;
    me->all->part[me->index] = mine;
    me->all->size[me->index] = n;
    pthread_barrier_wait(&me->all->barrier);
    *all = NULL;
    if (me->index == 0) {
        for (k = 0; k < me->count; k++)
            total += me->all->size[k];
        *all = malloc(total + 1);
        for (k = 0; *all && k < me->count; k++) {
            memcpy(*all + at, me->all->part[k], me->all->size[k]);
            sizes[k] = me->all->size[k];
            at += me->all->size[k];
        }
    }
    pthread_barrier_wait(&me->all->barrier);
    if (me->sabotage && me->gathers++ == 0) { /* after the start: no folder for its rows */
        snprintf(path, sizeof path, "%s/rows", me->scratch);
        assert_int_equal(rmdir(path), 0);
        assert_non_null(f = fopen(path, "w"));
        fclose(f);
    }
    return me->index == 0 && !*all;
}

static int on_window(const tn_sweep_progress *p, void *user)
{
    process *me = user;
    (void)p;
    return ++me->windows == me->stop_after;
}

static void *run_process(void *arg)
{
    process *me = arg;
    tn_sweep_share sh;
    memset(&sh, 0, sizeof sh);
    sh.index = me->index;
    sh.count = me->count;
    sh.scratch = me->index ? me->scratch : NULL;
    sh.broadcast = broadcast;
    sh.gather = gather;
    sh.user = me;
    sh.window = 4; /* several windows of the 12 falls (0 would run them in one) */
    tn_error_clear(&me->err);
    me->status = tn_sweep_run_shared(me->st, me->dir, 1, 0, &sh, me->index ? NULL : on_window,
                                     me, &me->stopped, &me->err);
    return NULL;
}

/* how a run goes wrong: the last process's scratch (a path given, or its rows lost), or the
 * leader stopping after some windows */
typedef struct mishap {
    const char *bad_scratch;
    int sabotage;
    int stop_after;
} mishap;

/* runs the study on n in-memory processes into dir, each but the leader with a scratch */
static void run_shared(const tn_study *st, const char *dir, int n, mishap m, process *procs)
{
    shared all;
    pthread_t th[NPROC];
    int k;
    memset(&all, 0, sizeof all);
    pthread_barrier_init(&all.barrier, NULL, (unsigned)n);
    for (k = 0; k < n; k++) {
        memset(&procs[k], 0, sizeof procs[k]);
        procs[k].all = &all;
        procs[k].index = k;
        procs[k].count = n;
        procs[k].st = st;
        procs[k].dir = dir;
        procs[k].stop_after = m.stop_after;
        procs[k].sabotage = k == n - 1 && m.sabotage;
        if (k > 0 && m.bad_scratch && k == n - 1) {
            snprintf(procs[k].scratch, sizeof procs[k].scratch, "%s", m.bad_scratch);
        } else if (k > 0) {
            snprintf(procs[k].scratch, sizeof procs[k].scratch, "%s.scratch%d", dir, k);
            assert_int_equal(mkdir(procs[k].scratch, 0777), 0);
        }
    }
    for (k = 0; k < n; k++)
        assert_int_equal(pthread_create(&th[k], NULL, run_process, &procs[k]), 0);
    for (k = 0; k < n; k++)
        pthread_join(th[k], NULL);
    pthread_barrier_destroy(&all.barrier);
}

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long len;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)len + 1);
    *n = fread(buf, 1, (size_t)len, f);
    fclose(f);
    return buf;
}

/* a and b hold the same bytes at rel */
static void same_file(const char *a, const char *b, const char *rel)
{
    char pa[512], pb[512];
    size_t na = 0, nb = 0;
    char *x, *y;
    snprintf(pa, sizeof pa, "%s/%s", a, rel);
    snprintf(pb, sizeof pb, "%s/%s", b, rel);
    x = slurp(pa, &na);
    y = slurp(pb, &nb);
    if (!x || !y || na != nb || memcmp(x, y, na))
        fail_msg("%s differs from %s", pb, pa);
    free(x);
    free(y);
}

/* every file of a/sub is in b/sub with the same bytes; returns how many */
static int same_folder(const char *a, const char *b, const char *sub)
{
    char path[512], rel[512];
    DIR *d;
    struct dirent *e;
    int n = 0;
    snprintf(path, sizeof path, "%s/%s", a, sub);
    assert_non_null(d = opendir(path));
    while ((e = readdir(d)))
        if (e->d_name[0] != '.') {
            snprintf(rel, sizeof rel, "%s/%s", sub, e->d_name);
            same_file(a, b, rel);
            n++;
        }
    closedir(d);
    return n;
}

static int count_entries(const char *path)
{
    DIR *d = opendir(path);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)))
        n += e->d_name[0] != '.';
    closedir(d);
    return n;
}

static void remove_tree(const char *path)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", path);
    assert_int_equal(system(cmd), 0);
}

typedef struct fixture {
    tn_study *st;
    char root[64];
    char alone[128];
} fixture;

static int setup(void **state)
{
    fixture *fx = calloc(1, sizeof *fx);
    tn_error err;
    int stopped = 0;
    snprintf(fx->root, sizeof fx->root, "/tmp/tentou-share-XXXXXX");
    if (!mkdtemp(fx->root) || !(fx->st = tn_study_new()) ||
        tn_study_load(fx->st, STUDY, &err) != TN_OK)
        return -1;
    snprintf(fx->alone, sizeof fx->alone, "%s/alone", fx->root);
    if (tn_sweep_run(fx->st, fx->alone, 2, 0, NULL, NULL, &stopped, &err) != TN_OK)
        return -1;
    *state = fx;
    return 0;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    remove_tree(fx->root);
    tn_study_free(fx->st);
    free(fx);
    return 0;
}

static void shared_is_one_process(void **state)
{
    fixture *fx = *state;
    process procs[NPROC];
    mishap none = {NULL, 0, 0};
    char dir[160];
    int k;
    snprintf(dir, sizeof dir, "%s/shared", fx->root);
    run_shared(fx->st, dir, NPROC, none, procs);
    for (k = 0; k < NPROC; k++) {
        assert_int_equal(procs[k].status, TN_OK);
        assert_int_equal(procs[k].stopped, 0);
    }
    same_file(fx->alone, dir, "falls.csv");
    same_file(fx->alone, dir, "falls.schema.json");
    assert_int_equal(same_folder(fx->alone, dir, "rows"), 12);
    assert_int_equal(same_folder(fx->alone, dir, "imu"), 12);
    /* every fall keeps its body, report, trajectory and BVH: fall 4 ran on process 1, 5 on 2 */
    assert_int_equal(same_folder(fx->alone, dir, "falls/000004"), 4);
    assert_int_equal(same_folder(fx->alone, dir, "falls/000005"), 4);
    assert_int_equal(count_entries(dir), count_entries(fx->alone));
    for (k = 1; k < NPROC; k++) /* the scratch folders end empty */
        assert_int_equal(count_entries(procs[k].scratch), 0);
}

/* every process returned the same failure, and the leader wrote no table */
static void failed_alike(const process *procs, int n, const char *dir, tn_status code,
                         const char *message)
{
    char path[200];
    int k;
    for (k = 0; k < n; k++) {
        assert_int_equal(procs[k].status, code);
        assert_string_equal(procs[k].err.file, procs[0].err.file);
        assert_non_null(strstr(procs[k].err.message, message));
    }
    snprintf(path, sizeof path, "%s/falls.csv", dir);
    assert_int_not_equal(access(path, F_OK), 0);
}

static void one_failure_is_all(void **state)
{
    fixture *fx = *state;
    process procs[NPROC];
    mishap at_start = {NULL, 0, 0}, in_window = {NULL, 1, 0};
    char dir[160], bad[200];
    FILE *f;
    /* the last process's scratch is a file, not a folder: it fails at the start */
    snprintf(dir, sizeof dir, "%s/failed-start", fx->root);
    snprintf(bad, sizeof bad, "%s/not-a-folder", fx->root);
    assert_non_null(f = fopen(bad, "w"));
    fclose(f);
    at_start.bad_scratch = bad;
    run_shared(fx->st, dir, NPROC, at_start, procs);
    failed_alike(procs, NPROC, dir, TN_ERR_IO, "not a folder");
    assert_string_equal(procs[0].err.file, bad);
    /* its rows' folder gone after the start: it fails in the first window */
    snprintf(dir, sizeof dir, "%s/failed-window", fx->root);
    run_shared(fx->st, dir, NPROC, in_window, procs);
    failed_alike(procs, NPROC, dir, TN_ERR_IO, "cannot create a file in its folder");
    assert_non_null(strstr(procs[0].err.file, procs[NPROC - 1].scratch));
}

static void stop_is_all_and_resumes(void **state)
{
    fixture *fx = *state;
    process procs[NPROC];
    mishap stop = {NULL, 0, 1};
    char dir[160];
    tn_error err;
    int k, stopped = 0;
    /* two processes: windows of 2 x 4 falls, the leader stops after the first */
    snprintf(dir, sizeof dir, "%s/stopped", fx->root);
    run_shared(fx->st, dir, 2, stop, procs);
    for (k = 0; k < 2; k++) {
        assert_int_equal(procs[k].status, TN_OK);
        assert_int_equal(procs[k].stopped, 1);
    }
    assert_int_equal(count_entries(dir) > 0, 1);
    snprintf(dir + strlen(dir), sizeof dir - strlen(dir), "/rows");
    assert_int_equal(count_entries(dir), 8);
    dir[strlen(dir) - 5] = '\0';
    assert_int_equal(tn_sweep_run(fx->st, dir, 1, 1, NULL, NULL, &stopped, &err), TN_OK);
    assert_int_equal(stopped, 0);
    same_file(fx->alone, dir, "falls.csv");
    assert_int_equal(same_folder(fx->alone, dir, "imu"), 12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shared_is_one_process),
        cmocka_unit_test(one_failure_is_all),
        cmocka_unit_test(stop_is_all_and_resumes),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
