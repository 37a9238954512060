/* Progress display for long GA runs: on a terminal, one line redrawn in place (bar,
 * generation, best and mean, evaluations per second, ETA); otherwise plain lines at a fixed
 * interval of search time, so logs stay short. */
#ifndef TENTOU_TOOLS_PROGRESS_H
#define TENTOU_TOOLS_PROGRESS_H

#include <stdio.h>

#include "tentou/ga.h"

typedef struct tnt_progress {
    FILE *out;           /* where to write (not owned), usually stderr */
    int tty;             /* 1: redraw one line; 0: plain lines */
    const char *label;   /* name of the fitness, e.g. "damage" (not owned) */
    double interval;     /* plain mode: seconds of search time between lines; default 10 */
    double next_line;    /* search time of the next line (tty: next redraw, at most 10/s) */
    int drawn;           /* tty mode: a line is on screen and needs a newline at the end */
    int shown;           /* tnt_progress_runs' plain lines: the level last shown, plus one */
} tnt_progress;

/* Sets p up for out, detecting a terminal with isatty; label may be NULL ("fitness"). */
void tnt_progress_init(tnt_progress *p, FILE *out, const char *label);
/* Shows one generation's report. */
void tnt_progress_update(tnt_progress *p, const tn_ga_progress *g);
/* Several runs' progress as one display (tentou batch --shared): done of total generations
 * (over every run), runs_done of runs finished, evaluations and seconds since they started.
 * On a terminal the bar is redrawn (at most ten times a second); otherwise a line when
 * `level` (the generation every run has finished) rose, at most one per interval of seconds,
 * and the last, once every run is done. */
void tnt_progress_runs(tnt_progress *p, int done, int total, int level, int runs_done,
                       int runs, long evaluations, double seconds);
/* Ends the display (the newline after a redrawn line). */
void tnt_progress_finish(tnt_progress *p);
/* A tn_ga_callback over a tnt_progress (user); always returns 0 (never stops the run). */
int tnt_progress_callback(const tn_ga_progress *g, void *user);
/* Writes a duration as "42s", "3m05s" or "1h02m" into buf. */
void tnt_format_duration(double seconds, char *buf, size_t size);

#endif
