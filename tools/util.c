/* Small helpers shared by the subcommands: the error format, folders, paths. */
#include "tools.h"

#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int tnt_fail(const char *prog, const tn_error *err)
{
    char buf[1024];
    tn_error_format(err, buf, sizeof buf);
    fprintf(stderr, "%s: %s\n", prog, buf);
    return 1;
}

int tnt_failf(const char *prog, const char *file, const char *fmt, ...)
{
    tn_error err;
    va_list ap;
    tn_error_set(&err, TN_ERR_IO, file, 0, 0, "%s", "");
    va_start(ap, fmt);
    vsnprintf(err.message, sizeof err.message, fmt, ap);
    va_end(ap);
    return tnt_fail(prog, &err);
}

int tnt_make_dir(const char *dir, tn_error *err)
{
    struct stat st;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "cannot create the output folder: %s",
                     strerror(errno));
        return -1;
    }
    if (stat(dir, &st) != 0) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "cannot use the output folder: %s",
                     strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "not a folder");
        return -1;
    }
    if (access(dir, W_OK) != 0) {
        tn_error_set(err, TN_ERR_IO, dir, 0, 0, "the output folder is not writable: %s",
                     strerror(errno));
        return -1;
    }
    return 0;
}

int tnt_dir_has_entries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int found = 0;
    if (!d)
        return 0; /* absent (or not a folder: tnt_make_dir says so) */
    while (!found && (e = readdir(d)) != NULL)
        found = strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    closedir(d);
    return found;
}

void tnt_join(char *out, size_t size, const char *dir, const char *name)
{
    snprintf(out, size, "%s/%s", dir, name);
}

/* Lexical: "a/./b" -> "a/b", "a/x/../b" -> "a/b"; leading "../" and "/.." stay. The loaders
 * join a file's folder to the relative paths it names, so this only undoes that join. */
void tnt_clean_path(const char *path, char *out, size_t size)
{
    char buf[4096], *seg[512], *p, *save = NULL;
    int n = 0, i, absolute = path[0] == '/';
    size_t len = 0;
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf || size == 0) {
        snprintf(out, size, "%s", path);
        return;
    }
    for (p = strtok_r(buf, "/", &save); p && n < 512; p = strtok_r(NULL, "/", &save)) {
        if (!strcmp(p, "."))
            continue;
        if (!strcmp(p, "..") && n > 0 && strcmp(seg[n - 1], ".."))
            n--;
        else if (!(strcmp(p, "..") == 0 && absolute && n == 0))
            seg[n++] = p;
    }
    out[0] = '\0';
    if (absolute)
        len = (size_t)snprintf(out, size, "/");
    for (i = 0; i < n && len < size; i++)
        len += (size_t)snprintf(out + len, size - len, "%s%s", i ? "/" : "", seg[i]);
    if (!out[0] && path[0])
        snprintf(out, size, ".");
}

tn_status tnt_load_body(tn_model *m, const char *path, const char *ranges, tn_error *err)
{
    size_t n = strlen(path);
    tn_urdf_import info;
    tn_status st;
    if (n < 5 || strcmp(path + n - 5, ".urdf") != 0)
        return tn_model_load(m, path, ranges, err);
    st = tn_urdf_load(m, path, ranges, &info, err);
    if (st == TN_OK)
        fprintf(stderr, "tentou: %s: %s\n", path, info.note);
    return st;
}

void tnt_body_note(const tn_scenario *sc)
{
    if (sc->body_note[0])
        fprintf(stderr, "tentou: %s: %s\n", sc->body_path, sc->body_note);
}

int tnt_workers(long asked, long most)
{
    if (asked == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        asked = n < 1 ? 1 : n;
    }
    return (int)(asked > most ? most : asked);
}
