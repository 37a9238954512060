/* tentou sweep STUDY -o DIR [--threads N] [--lanes N] [--resume]
 * Runs every fall of a study into a dataset: DIR/falls.csv and its schema, per-fall IMU and
 * extra files. Resumable: a killed or interrupted sweep continues with --resume. */
#include "mpi.h"
#include "opts.h"
#include "progress.h"
#include "sweep_media.h"
#include "tools.h"

#include <signal.h>
#include <stdio.h>
#include <unistd.h>

static const char usage[] =
    "usage: tentou sweep STUDY -o DIR [--threads N] [--lanes N] [--resume]\n"
    "  Runs every fall of the study file (docs/study-format.md) and writes the dataset:\n"
    "  DIR/falls.csv (one row per fall: the variables and the labels, units in its header\n"
    "  comments), DIR/falls.schema.json, DIR/imu/NNNNNN.csv per fall when the study has an\n"
    "  IMU, DIR/falls/NNNNNN/ when it asks for trajectories, reports, BVH, filmstrips\n"
    "  (filmstrip.png) or videos (fall.mp4; both drawn by tentou-view, videos through ffmpeg),\n"
    "  with the fall's own body (body.yaml: the study's body scaled to the fall's subject).\n"
    "  -o, --output DIR  output folder (created if missing)\n"
    "  --threads N       worker threads, 0 = every core (default 0); results never depend on it\n"
    "  --lanes N         at most N falls side by side per thread (8, 4; 1 = one by one;\n"
    "                    default 8, or what the processor has); results never depend on it\n"
    "  --resume          continue the sweep of DIR (same study file): finished falls are kept\n"
    "  Ctrl-C stops after the falls being run; --resume continues.\n"
    "  Under mpirun (make MPI=1) the ranks share the falls, each with its threads; rank 0\n"
    "  alone writes DIR and draws the filmstrips and videos (docs/mpi.md).\n";

#define PROG "tentou sweep"

static volatile sig_atomic_t stop_flag;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

typedef struct display {
    FILE *out;
    int tty;
    double next;  /* seconds of the next line (tty: redraw) */
} display;

/* a bar with falls/s and the ETA on a terminal; otherwise a plain line every 10 s */
static int show(const tn_sweep_progress *p, void *user)
{
    display *d = user;
    long ran = p->done - p->resumed, left = p->total - p->done;
    double rate = p->seconds > 0 ? (double)ran / p->seconds : 0.0;
    int last = p->done == p->total, fill, i;
    char eta[32], bar[25];
    tnt_mpi_unit("window");
    if (!last && p->seconds < d->next)
        return stop_flag;
    d->next = p->seconds + (d->tty ? 0.1 : 10.0);
    tnt_format_duration(rate > 0 ? (double)left / rate : -1.0, eta, sizeof eta);
    if (d->tty) {
        fill = p->total > 0 ? (int)(24L * p->done / p->total) : 24;
        for (i = 0; i < 24; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[24] = '\0';
        fprintf(d->out, "\r[%s] %ld/%ld falls  %.1f falls/s  ETA %s\033[K", bar, p->done,
                p->total, rate, eta);
    } else {
        fprintf(d->out, "sweep: %ld/%ld falls, %.1f falls/s, ETA %s\n", p->done, p->total, rate,
                eta);
    }
    fflush(d->out);
    return stop_flag;
}

int tnt_cmd_sweep(int argc, char **argv)
{
    const char *dir = NULL, *pos[1];
    long threads = 0, lanes = 8;
    int resume = 0, npos, stopped = 0, rc;
    const tnt_opt opts[] = {
        {"output", 'o', TNT_OPT_STRING, &dir, 0, 0, NULL},
        {"threads", 0, TNT_OPT_INT, &threads, 0, 256, NULL},
        {"lanes", 0, TNT_OPT_INT, &lanes, 1, 8, NULL},
        {"resume", 0, TNT_OPT_FLAG, &resume, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    tn_study *st;
    tn_error err;
    display d;
    tn_status e;
    struct sigaction sa;
    tn_sweep_share share;
    char scratch[TN_PATH_MAX];
    int lead = tnt_mpi_leader();

    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a STUDY file");
    if (!dir)
        return tnt_opts_error(PROG, "needs an output folder: -o DIR");
    if (threads == 0)
        threads = tnt_workers(0, 256);
    if (!(st = tn_study_new())) {
        return tnt_failf(PROG, NULL, "out of memory");
    }
    tn_error_clear(&err);
    e = tn_study_load(st, pos[0], &err);
    if (!tnt_mpi_all(e == TN_OK)) { /* every rank reads the study; any failing stops all */
        tn_study_free(st);
        if (e == TN_OK)
            return 1;
        return tnt_fail(PROG, &err);
    }
    st->lanes = (int)lanes;
    if (!tnt_mpi_all(tnt_mpi_share_sweep(&share, scratch, sizeof scratch) == 0)) {
        tn_study_free(st);
        if (scratch[0])
            rmdir(scratch);
        return lead ? tnt_failf(PROG, NULL, "a rank cannot make its scratch folder") : 1;
    }
    d.out = stderr;
    d.tty = isatty(fileno(stderr));
    d.next = 0;
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    tnt_mpi_begin();
    e = tn_sweep_run_shared(st, dir, (int)threads, resume, &share, lead ? show : NULL, &d,
                            &stopped, &err);
    if (scratch[0])
        rmdir(scratch);
    if (d.tty && lead)
        fputc('\n', stderr);
    if (e != TN_OK) { /* the same error on every rank: the leader says it */
        tn_study_free(st);
        return lead ? tnt_fail(PROG, &err) : 1;
    }
    /* the filmstrips and videos: drawn by the leader alone, from the files it holds */
    if (lead && !stopped && (rc = tnt_sweep_media(st, dir, &stop_flag)) != 0) {
        stopped = rc == 130;
        if (!stopped) {
            tn_study_free(st);
            return rc;
        }
    }
    if (lead && stopped)
        fprintf(stderr, "sweep: stopped; 'tentou sweep %s -o %s --resume' continues\n", pos[0],
                dir);
    else if (lead)
        printf("sweep: %ld falls -> %s/falls.csv\n", st->samples, dir);
    tn_study_free(st);
    return stopped ? 130 : 0;
}
