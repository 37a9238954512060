/* The pictures and videos of a sweep's falls: each fall that asks for them (outputs:
 * filmstrip, video) drawn from its kept trajectory with its own body file (body.yaml: the
 * study's body scaled to the fall's subject, the model it ran) and its own floor (the base
 * scenario's height, the fall's stiffness and damping) by tentou-view's offscreen renderer
 * (its video through ffmpeg) into DIR/falls/NNNNNN/filmstrip.png and fall.mp4. The library
 * never draws, so the command does, after the sweep. The viewer writes each file atomically:
 * one that exists is whole, and a resumed sweep draws only the missing ones. */
#include "sweep_media.h"
#include "tools.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#define PROG "tentou sweep"

/* tentou-view beside this program (the build's bin/, or where both are installed), else the
 * name alone for PATH */
static void viewer_path(char *out, size_t size)
{
    char self[TN_PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    char *slash;
    if (n > 0) {
        self[n] = '\0';
        if ((slash = strrchr(self, '/'))) {
            *slash = '\0';
            snprintf(out, size, "%s/tentou-view", self);
            if (access(out, X_OK) == 0)
                return;
        }
    }
    snprintf(out, size, "tentou-view");
}

/* the floor fall fv ran on, as the viewer's options: the base scenario's height, and the
 * stiffness and damping the fall's variables give (the base scenario's when not varied), in
 * digits that read back to the same doubles */
typedef struct floor_args {
    char height[32], stiffness[32], damping[32];
} floor_args;

static void fall_floor(const tn_study *st, const tn_fall_values *fv, floor_args *fa)
{
    snprintf(fa->height, sizeof fa->height, "%.17g", st->base.model.opt.floor_height);
    snprintf(fa->stiffness, sizeof fa->stiffness, "%.17g", fv->v[TN_VAR_FLOOR_STIFFNESS]);
    snprintf(fa->damping, sizeof fa->damping, "%.17g", fv->v[TN_VAR_FLOOR_DAMPING]);
}

/* runs the viewer on trajectory traj with the fall's body file and floor, the option and
 * value given, out to `out`; its own messages go to stderr, its report line nowhere. 0 when
 * it wrote out. */
static int draw(const char *viewer, const char *traj, const char *body, const floor_args *fl,
                const char *opt, const char *out, const char *extra, const char *value)
{
    char *argv[17];
    posix_spawn_file_actions_t fa;
    pid_t pid;
    int status, e, k = 0;
    argv[k++] = (char *)"tentou-view";
    argv[k++] = (char *)"--offscreen";
    argv[k++] = (char *)traj;
    argv[k++] = (char *)"--model";
    argv[k++] = (char *)body;
    argv[k++] = (char *)"--floor-height";
    argv[k++] = (char *)fl->height;
    argv[k++] = (char *)"--floor-stiffness";
    argv[k++] = (char *)fl->stiffness;
    argv[k++] = (char *)"--floor-damping";
    argv[k++] = (char *)fl->damping;
    argv[k++] = (char *)opt;
    argv[k++] = (char *)out;
    if (extra) {
        argv[k++] = (char *)extra;
        argv[k++] = (char *)value;
    }
    argv[k] = NULL;
    if (posix_spawn_file_actions_init(&fa) ||
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0))
        return tnt_failf(PROG, out, "cannot start tentou-view: %s", strerror(errno));
    e = strchr(viewer, '/') ? posix_spawn(&pid, viewer, &fa, NULL, argv, environ)
                            : posix_spawnp(&pid, viewer, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (e)
        return tnt_failf(PROG, out, "cannot start %s (it draws the filmstrips and videos; "
                         "make builds it): %s", viewer, strerror(e));
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return tnt_failf(PROG, out, "lost tentou-view: %s", strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return tnt_failf(PROG, out, "tentou-view could not draw it (%s %d)",
                         WIFEXITED(status) ? "exit status" : "signal",
                         WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    return 0;
}

int tnt_sweep_media(const tn_study *st, const char *dir, const volatile sig_atomic_t *stop)
{
    static const struct {
        int flag;
        const char *file, *opt, *extra, *value;
    } kind[] = {{TN_OUT_FILMSTRIP, "filmstrip.png", "--filmstrip", "--every", "250"},
                {TN_OUT_VIDEO, "fall.mp4", "--video", NULL, NULL}};
    char viewer[TN_PATH_MAX + 16];
    tn_fall_values *fv;
    long i, drawn = 0;
    size_t k;
    int rc = 0;
    if (!(st->outputs & (TN_OUT_FILMSTRIP | TN_OUT_VIDEO)))
        return 0;
    if (!(fv = tn_study_falls(st)))
        return tnt_failf(PROG, dir, "out of memory for the falls' values");
    viewer_path(viewer, sizeof viewer);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0); /* Mesa's software renderer, unless chosen */
    for (i = 0; i < st->samples && !*stop && !rc; i++) {
        char traj[TN_PATH_MAX + 64], body[TN_PATH_MAX + 64], out[TN_PATH_MAX + 64];
        int want = tn_study_outputs(st, i);
        floor_args fl;
        snprintf(traj, sizeof traj, "%s/falls/%06ld/trajectory.csv", dir, i);
        snprintf(body, sizeof body, "%s/falls/%06ld/body.yaml", dir, i);
        if (!(want & (TN_OUT_FILMSTRIP | TN_OUT_VIDEO)) || access(traj, R_OK) != 0)
            continue; /* not asked, or no trajectory: the fall blew up (its row says so) */
        fall_floor(st, &fv[i], &fl);
        for (k = 0; k < sizeof kind / sizeof kind[0] && !rc; k++) {
            if (!(want & kind[k].flag))
                continue;
            snprintf(out, sizeof out, "%s/falls/%06ld/%s", dir, i, kind[k].file);
            if (access(out, F_OK) == 0)
                continue; /* drawn by an earlier run */
            if (draw(viewer, traj, body, &fl, kind[k].opt, out, kind[k].extra, kind[k].value))
                rc = 1;
            else
                drawn++;
        }
    }
    free(fv);
    if (drawn)
        fprintf(stderr, "sweep: drew %ld filmstrip and video files\n", drawn);
    return rc ? rc : *stop ? 130 : 0;
}
