/* The lists of `tentou batch` (tools/cmd_batch.c) and their evolve lines run at once on one
 * set of evaluation lanes (tools/cmd_batch_shared.c). */
#ifndef TENTOU_TOOLS_BATCH_H
#define TENTOU_TOOLS_BATCH_H

#include "tools.h"

#define TNT_BATCH_WORDS 64
#define TNT_BATCH_LINE 4096

/* a line of the list, its words split in place */
typedef struct tnt_batch_run {
    int line;
    int argc;
    char *argv[TNT_BATCH_WORDS + 1];
    const char *log; /* NULL: the program's own output */
    int append;
    char text[TNT_BATCH_LINE];
} tnt_batch_run;

/* a run as its line: parsed again when it runs (its words point into its own text) */
typedef struct tnt_batch_entry {
    int line;
    char text[TNT_BATCH_LINE];
} tnt_batch_entry;

/* One line into r (checked by read_list before); 0 when it is a run, 1 when blank, -1 on an
 * error (err set). */
int tnt_batch_parse_line(const char *path, int line, const char *text, tnt_batch_run *r,
                         tn_error *err);
/* Opens a run's log (truncated, or appended to with >>): the descriptor, or -1 with the error
 * printed. */
int tnt_batch_open_log(const tnt_batch_run *r);
/* Sends stdout and stderr to fd (saved[2] keeps them) until tnt_batch_restore; fd < 0: no
 * change. */
void tnt_batch_redirect(int fd, int saved[2]);
void tnt_batch_restore(int saved[2]);

/* Runs the n evolve lines of the list at path at once, each GA in a thread of its own, all
 * evaluated by one tn_fitness_shared of `threads` workers (0: every core); returns the exit
 * status. */
int tnt_batch_shared(const char *path, const tnt_batch_entry *list, int n, int threads);

#endif
