/* The scratch folder and input files of fuzz.h. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "fuzz.h"

#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[64];
static char path[sizeof dir + 64];

static void remove_workdir(void)
{
    static const char *const names[] = {"humanoid.yaml", "ranges", "input.yaml", "input.csv",
                                        "input.ckpt", "input.dae", "scenarios/input.yaml",
                                        "scenarios", NULL};
    char p[sizeof path];
    int i;
    for (i = 0; names[i]; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        if (unlink(p))
            rmdir(p);
    }
    rmdir(dir);
}

static int link_model(const char *what, const char *as)
{
    char target[PATH_MAX], p[sizeof path];
    if (!realpath(what, target)) {
        fprintf(stderr, "fuzz: %s not found: run from the project's top folder\n", what);
        return -1;
    }
    snprintf(p, sizeof p, "%s/%s", dir, as);
    return symlink(target, p);
}

const char *tnf_workdir(void)
{
    char p[sizeof path];
    if (dir[0])
        return dir;
    /* memory-backed when there is one: rewriting a file on a disk's file system can cost a
     * journal flush (ext4's auto_da_alloc), milliseconds per input */
    snprintf(dir, sizeof dir, "%s/tentou-fuzz-XXXXXX",
             access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    if (!mkdtemp(dir)) {
        perror("fuzz: mkdtemp");
        exit(1);
    }
    atexit(remove_workdir);
    snprintf(p, sizeof p, "%s/scenarios", dir);
    if (mkdir(p, 0700) || link_model("models/humanoid.yaml", "humanoid.yaml") ||
        link_model("models/ranges", "ranges"))
        exit(1);
    return dir;
}

const char *tnf_input_file(const char *name, const uint8_t *data, size_t size)
{
    int fd;
    ssize_t w = 0;
    snprintf(path, sizeof path, "%s/%s", tnf_workdir(), name);
    fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0)
        return NULL;
    while (size && (w = write(fd, data, size)) > 0) {
        data += w;
        size -= (size_t)w;
    }
    close(fd);
    return w < 0 ? NULL : path;
}
