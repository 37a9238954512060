/* Small helpers shared by the subcommands: errors, folders, atomic files. */
#include "tools.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int tnt_fail(const tn_error *err)
{
    char buf[1024];
    tn_error_format(err, buf, sizeof buf);
    fprintf(stderr, "tentou: %s\n", buf);
    return 1;
}

int tnt_usage_error(const char *cmd, const char *fmt, const char *arg)
{
    fprintf(stderr, "tentou %s: ", cmd);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(see 'tentou %s --help')\n", cmd);
    return 2;
}

int tnt_make_dir(const char *dir, tn_error *err)
{
    struct stat st;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "cannot create the output folder: %s",
                     strerror(errno));
        return -1;
    }
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "not a folder");
        return -1;
    }
    if (access(dir, W_OK) != 0) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "the output folder is not writable");
        return -1;
    }
    return 0;
}

FILE *tnt_atomic_open(const char *path, char *temp, size_t size, tn_error *err)
{
    FILE *f;
    snprintf(temp, size, "%s.tmp", path);
    f = fopen(temp, "w");
    if (!f)
        tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot write: %s", strerror(errno));
    return f;
}

int tnt_atomic_close(FILE *f, const char *temp, const char *path, tn_error *err)
{
    int bad = ferror(f);
    bad |= fflush(f);
    bad |= fsync(fileno(f));
    bad |= fclose(f);
    if (bad || rename(temp, path) != 0) {
        remove(temp);
        tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot write the file");
        return -1;
    }
    return 0;
}

void tnt_join(char *out, size_t size, const char *dir, const char *name)
{
    snprintf(out, size, "%s/%s", dir, name);
}
