/* Progress display for long GA runs (see progress.h). */
#include "progress.h"

#include <limits.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#define BAR 24 /* characters of the bar */


void tnt_progress_init(tnt_progress *p, FILE *out, const char *label)
{
    memset(p, 0, sizeof *p);
    p->out = out;
    p->tty = out && isatty(fileno(out));
    p->label = label ? label : "fitness";
    p->interval = 10.0;
}

void tnt_format_duration(double s, char *buf, size_t size)
{
    long t;
    if (!(s >= 0.0) || s > 1e9) {
        snprintf(buf, size, "?");
        return;
    }
    t = (long)(s + 0.5);
    if (t < 60)
        snprintf(buf, size, "%lds", t);
    else if (t < 3600)
        snprintf(buf, size, "%ldm%02lds", t / 60, t % 60);
    else
        snprintf(buf, size, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
}

void tnt_progress_update(tnt_progress *p, const tn_ga_progress *g)
{
    double rate = g->seconds > 0.0 ? (double)g->evaluations / g->seconds : 0.0;
    double per_gen = g->generation > 0 ? g->seconds / g->generation : 0.0;
    int last = g->generation >= g->generations;
    char eta[32], elapsed[32];
    if (!p->out)
        return;
    tnt_format_duration(per_gen > 0.0 ? per_gen * (g->generations - g->generation) : -1.0, eta,
                        sizeof eta);
    tnt_format_duration(g->seconds, elapsed, sizeof elapsed);
    if (p->tty) {
        char bar[BAR + 1];
        if (g->generation > 0 && !last && g->seconds < p->next_line)
            return; /* at most ten redraws per second of search */
        p->next_line = g->seconds + 0.1;
        int fill = g->generations > 0 ? (int)((long)BAR * g->generation / g->generations) : BAR, i;
        for (i = 0; i < BAR; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[BAR] = '\0';
        fprintf(p->out, "\r[%s] %d/%d  best %s %.6g  mean %.6g  %.0f eval/s  %s %s\033[K", bar,
                g->generation, g->generations, p->label, g->best_ever, g->mean, rate,
                last ? "took" : "ETA", last ? elapsed : eta);
        p->drawn = 1;
        fflush(p->out);
        return;
    }
    /* plain lines: the first, then one per interval of search time, and the last */
    if (g->generation > 0 && !last && g->seconds < p->next_line)
        return;
    p->next_line = g->seconds + p->interval;
    fprintf(p->out, "generation %d/%d: best %s %.6g, mean %.6g, %d invalid, %ld evaluations, "
                    "%.1f eval/s, %s elapsed, ETA %s\n",
            g->generation, g->generations, p->label, g->best_ever, g->mean, g->invalid,
            g->evaluations, rate, elapsed, last ? "0s" : eta);
    fflush(p->out);
}

void tnt_progress_runs(tnt_progress *p, int done, int total, int level, int runs_done,
                       int runs, long evaluations, double seconds)
{
    double rate = seconds > 0.0 ? (double)evaluations / seconds : 0.0;
    int last = runs_done >= runs;
    char eta[32], elapsed[32];
    if (!p->out)
        return;
    tnt_format_duration(done > 0 ? seconds * (total - done) / done : -1.0, eta, sizeof eta);
    tnt_format_duration(seconds, elapsed, sizeof elapsed);
    if (p->tty) {
        char bar[BAR + 1];
        int fill = total > 0 ? (int)((long)BAR * done / total) : BAR, i;
        if (!last && seconds < p->next_line)
            return;
        p->next_line = seconds + 0.1;
        for (i = 0; i < BAR; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[BAR] = '\0';
        fprintf(p->out, "\r[%s] %d/%d generations  %d/%d runs done  %.0f eval/s  %s %s\033[K",
                bar, done, total, runs_done, runs, rate, last ? "took" : "ETA",
                last ? elapsed : eta);
        p->drawn = 1;
        fflush(p->out);
        return;
    }
    if (last ? p->shown == INT_MAX : level < p->shown || seconds < p->next_line)
        return;
    p->shown = last ? INT_MAX : level + 1;
    p->next_line = seconds + p->interval;
    if (last)
        fprintf(p->out, "batch: all %d run%s done: %d generations, %ld evaluations, %.1f "
                        "eval/s, %s\n", runs, runs > 1 ? "s" : "", done, evaluations, rate,
                elapsed);
    else
        fprintf(p->out, "batch: generation %d done by every run: %d/%d generations, %d/%d runs "
                        "done, %ld evaluations, %.1f eval/s, %s elapsed, ETA %s\n",
                level, done, total, runs_done, runs, evaluations, rate, elapsed, eta);
    fflush(p->out);
}

void tnt_progress_finish(tnt_progress *p)
{
    if (p->out && p->tty && p->drawn)
        fputc('\n', p->out);
    p->drawn = 0;
}

int tnt_progress_callback(const tn_ga_progress *g, void *user)
{
    tnt_progress_update(user, g);
    return 0;
}
