/* Atomic file output: a temporary file beside the target (so rename stays on one file
 * system), written, flushed and fsync'ed, renamed over the target, and the folder fsync'ed so
 * the rename itself survives a crash (POSIX.1-2008 rename(2), fsync(2)). A reader sees the old
 * file or the whole new one, never half of it; a failure leaves the target untouched and no
 * temporary behind. Every writer of the library, the tools and the viewer goes through here. */
#include "tentou/base.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static pthread_mutex_t umask_lock = PTHREAD_MUTEX_INITIALIZER;

tn_status tn_atomic_open(tn_atomic_file *f, const char *path, tn_error *err)
{
    int fd;
    mode_t mask;
    memset(f, 0, sizeof *f);
    if (!path || !path[0])
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "no output path given");
    if (snprintf(f->path, sizeof f->path, "%s", path) >= (int)sizeof f->path ||
        snprintf(f->temp, sizeof f->temp, "%s.tmp.XXXXXX", path) >= (int)sizeof f->temp)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "the output path is too long");
    fd = mkstemp(f->temp);
    if (fd < 0)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot create a file in its folder: %s",
                            strerror(errno));
    /* mkstemp makes 0600; outputs are for other programs too, so the usual 0666 less umask.
     * umask is read by setting it: one thread at a time, or another thread writing at once
     * (several GAs' checkpoints) reads the 0 and leaves it set */
    pthread_mutex_lock(&umask_lock);
    mask = umask(0);
    umask(mask);
    pthread_mutex_unlock(&umask_lock);
    if (fchmod(fd, 0666 & ~mask) != 0 || !(f->fp = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        unlink(f->temp);
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot write: %s", strerror(e));
    }
    return TN_OK;
}

/* the folder part of path ("." when none) */
static void folder_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

tn_status tn_atomic_commit(tn_atomic_file *f, tn_error *err)
{
    char dir[sizeof f->path];
    int bad, e, dfd;
    if (!f->fp)
        return tn_error_set(err, TN_ERR_ARG, f->path, 0, 0, "the output is not open");
    bad = ferror(f->fp) || fflush(f->fp) != 0 || (!f->no_sync && fsync(fileno(f->fp)) != 0);
    e = errno;
    bad |= fclose(f->fp) != 0;
    f->fp = NULL;
    if (bad || rename(f->temp, f->path) != 0) {
        if (!bad)
            e = errno;
        unlink(f->temp);
        return tn_error_set(err, TN_ERR_IO, f->path, 0, 0, "cannot write: %s",
                            e ? strerror(e) : "write error");
    }
    if (f->no_sync)
        return TN_OK;
    /* make the rename durable; a failure here loses nothing already written */
    folder_of(f->path, dir, sizeof dir);
    dfd = open(dir, O_RDONLY);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return TN_OK;
}

void tn_atomic_abort(tn_atomic_file *f)
{
    if (f->fp) {
        fclose(f->fp);
        f->fp = NULL;
        unlink(f->temp);
    }
}
