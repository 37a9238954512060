/* Checks that a file writer of the library is atomic (header-only, test use; include it after
 * cmocka.h). The write is made to fail half-way by a file size limit (RLIMIT_FSIZE: the write
 * past it fails with EFBIG), which works for any user, root included. */
#ifndef TENTOU_TEST_WRITES_H
#define TENTOU_TEST_WRITES_H

#include "tentou.h"

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

/* Writes the file at path; ctx is the test's. */
typedef tn_status (*tt_writer)(const char *path, void *ctx, tn_error *err);

/* The whole file as a NUL-terminated string (free it), NULL when it cannot be read. */
static inline char *tt_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *s = NULL;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (s = malloc((size_t)n + 1)) && fread(s, 1, (size_t)n, f) == (size_t)n)
        s[n] = '\0';
    else
        free(s), s = NULL;
    fclose(f);
    return s;
}

/* Entries of dir other than "." and ".." */
static inline int tt_entries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)))
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    return n;
}

/* A write cut short by a file size limit of 64 bytes fails with TN_ERR_IO and leaves the old
 * target byte for byte and nothing else in its folder; a write without the limit replaces the
 * target with more than 64 new bytes, again with nothing beside it. Returns the new contents
 * (free them) for the caller's own checks. */
static inline char *tt_check_atomic_writer(tt_writer writer, void *ctx)
{
    static const char old[] = "the previous contents\n";
    char dir[] = "/tmp/tentou-write-XXXXXX", path[64], *text;
    struct rlimit lim, cut;
    void (*sig)(int);
    tn_error err;
    tn_status st;
    FILE *f;
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/out", dir);
    assert_non_null(f = fopen(path, "w"));
    fputs(old, f);
    assert_int_equal(fclose(f), 0);

    fflush(stdout); /* nothing of the test's own output may meet the limit */
    fflush(stderr);
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &lim), 0);
    cut = lim;
    cut.rlim_cur = 64;
    sig = signal(SIGXFSZ, SIG_IGN); /* the write fails with EFBIG instead of a signal */
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &cut), 0);
    st = writer(path, ctx, &err);
    setrlimit(RLIMIT_FSIZE, &lim);
    signal(SIGXFSZ, sig);
    assert_int_equal(st, TN_ERR_IO);
    assert_string_equal(err.file, path);
    text = tt_slurp(path);
    assert_non_null(text);
    assert_string_equal(text, old);
    free(text);
    assert_int_equal(tt_entries(dir), 1); /* no temporary behind */

    assert_int_equal(writer(path, ctx, &err), TN_OK);
    text = tt_slurp(path);
    assert_non_null(text);
    assert_true(strlen(text) > 64 && strcmp(text, old) != 0);
    assert_int_equal(tt_entries(dir), 1);
    unlink(path);
    rmdir(dir);
    return text;
}

#endif
