/* The scratch folder and input files of fuzz.h. */
#define _XOPEN_SOURCE 700 /* realpath, nftw */
#include "fuzz.h"

#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[64];
static char path[sizeof dir + 64];

static int remove_entry(const char *p, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(p);
}

/* the links are removed, never followed (FTW_PHYS) */
static void remove_workdir(void)
{
    nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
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

static int make_dir(const char *name)
{
    char p[sizeof path];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return mkdir(p, 0700);
}

/* models/scenarios/ file by file into scenarios/, where a study's "../scenarios/..." looks */
static int link_scenarios(void)
{
    char what[sizeof path], as[sizeof path];
    struct dirent *e;
    DIR *d = opendir("models/scenarios");
    int bad = !d;
    while (!bad && (e = readdir(d)))
        if (e->d_name[0] != '.' && strlen(e->d_name) < 40) {
            snprintf(what, sizeof what, "models/scenarios/%s", e->d_name);
            snprintf(as, sizeof as, "scenarios/%s", e->d_name);
            bad = link_model(what, as) != 0;
        }
    if (d)
        closedir(d);
    return bad;
}

const char *tnf_workdir(void)
{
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
    if (make_dir("scenarios") || make_dir("studies") || make_dir("urdf") ||
        link_model("models/humanoid.yaml", "humanoid.yaml") ||
        link_model("models/ranges", "ranges") || link_model("test/data/mesh", "mesh") ||
        link_model("test/data/urdf/cube.stl", "urdf/cube.stl") || link_scenarios())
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
