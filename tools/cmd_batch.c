/* tentou batch [--shared [--threads N]] LIST
 * Many independent runs as one job: the commands of LIST, one a line, each run as `tentou`
 * would run it. Under mpirun the ranks take whole runs -- line k of the list goes to rank
 * k mod N, which runs it alone (MPI_COMM_SELF) with its own threads -- so each run's results
 * are those of the same command run by itself. With --shared the list's evolve runs go at once
 * on one set of evaluation lanes (tools/cmd_batch_shared.c). The paper's group x seed grid is
 * such a list (scripts/paper.sh). */
#include "batch.h"
#include "mpi.h"
#include "opts.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage[] =
    "usage: tentou batch [--shared [--threads N]] LIST\n"
    "  Runs the tentou commands listed in LIST, one a line: `evolve ARGS`, `sweep ARGS` or\n"
    "  `fall ARGS`, words separated by spaces (no quoting); blank lines and lines starting\n"
    "  with # are skipped. A line may end with `> LOG` (or `>> LOG`, appended) to send that\n"
    "  run's output there. Under mpirun (make MPI=1) the ranks share the runs: the k-th run\n"
    "  goes to rank k mod N, which runs it alone with its own threads, so every run's\n"
    "  results are those of the command run by itself. A run that fails or is stopped\n"
    "  (Ctrl-C) ends its rank's list; the exit status is the first such run's (0: all ran).\n"
    "  --shared      the list's evolve runs at once, each GA in a thread of its own, every\n"
    "                one's falls evaluated by one set of worker lanes (a lane whose fall\n"
    "                ends takes the next genome of any run), up to 16 runs at a time, in\n"
    "                list order; each run writes what its line alone writes. Every line must\n"
    "                be an evolve (or evolve --resume DIR) of one scenario but for its range\n"
    "                table; a line that is not is refused, naming it, before anything runs.\n"
    "                A line's own --threads is not used; a run that fails does not stop\n"
    "                the others. Ctrl-C saves every run's checkpoint (exit status 130).\n"
    "                Not under mpirun.\n"
    "  --threads N   the shared lanes' worker threads, 0 = all cores (default 0)\n";

#define PROG "tentou batch"

typedef tnt_batch_run run;
typedef tnt_batch_entry entry;

/* the commands a list may hold: those that run alone on one rank */
static int listable(const char *name)
{
    return !strcmp(name, "evolve") || !strcmp(name, "sweep") || !strcmp(name, "fall");
}

int tnt_batch_parse_line(const char *path, int line, const char *text, run *r, tn_error *err)
{
    char *p, *word;
    size_t n = strlen(text);
    memset(r, 0, sizeof *r);
    r->line = line;
    if (n >= sizeof r->text)
        return tn_error_set(err, TN_ERR_PARSE, path, line, 1, "a line of more than %d bytes",
                            TNT_BATCH_LINE - 1), -1;
    memcpy(r->text, text, n + 1);
    for (p = r->text; (word = strtok(p, " \t\r\n")); p = NULL) {
        if (r->argc == 0 && word[0] == '#')
            return 1;
        if (r->argc == TNT_BATCH_WORDS)
            return tn_error_set(err, TN_ERR_PARSE, path, line, (int)(word - r->text) + 1,
                                "more than %d words", TNT_BATCH_WORDS), -1;
        r->argv[r->argc++] = word;
    }
    if (r->argc == 0)
        return 1;
    if (r->argc >= 2 && (!strcmp(r->argv[r->argc - 2], ">") ||
                         !strcmp(r->argv[r->argc - 2], ">>"))) {
        r->append = r->argv[r->argc - 2][1] == '>';
        r->log = r->argv[r->argc - 1];
        r->argc -= 2;
    }
    for (n = 0; n < (size_t)r->argc; n++)
        if (r->argv[n][0] == '>')
            return tn_error_set(err, TN_ERR_PARSE, path, line, (int)(r->argv[n] - r->text) + 1,
                                "'>' only as the last but one word: `> LOG` or `>> LOG`"), -1;
    if (r->argc == 0)
        return tn_error_set(err, TN_ERR_PARSE, path, line, 1, "no command before its log"), -1;
    if (!listable(r->argv[0]))
        return tn_error_set(err, TN_ERR_PARSE, path, line, (int)(r->argv[0] - r->text) + 1,
                            "'%s' is not a command a list runs (evolve, sweep, fall)",
                            r->argv[0]), -1;
    r->argv[r->argc] = NULL;
    return 0;
}

/* every run of the list at path (malloc'ed, *n of them, each line checked), or NULL */
static entry *read_list(const char *path, int *n, tn_error *err)
{
    char text[TNT_BATCH_LINE + 2];
    entry *list = NULL, *more;
    int cap = 0, line = 0, rc;
    run r;
    FILE *f = fopen(path, "r");
    *n = 0;
    if (!f) {
        tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read: %s", strerror(errno));
        return NULL;
    }
    while (fgets(text, sizeof text, f)) {
        if ((rc = tnt_batch_parse_line(path, ++line, text, &r, err)) < 0)
            goto fail;
        if (rc > 0)
            continue;
        if (*n == cap) {
            cap = cap ? 2 * cap : 16;
            if (!(more = realloc(list, sizeof *list * (size_t)cap))) {
                tn_error_set(err, TN_ERR_NOMEM, path, line, 0, "out of memory");
                goto fail;
            }
            list = more;
        }
        list[*n].line = line;
        memcpy(list[*n].text, text, strlen(text) + 1);
        (*n)++;
    }
    fclose(f);
    if (*n == 0) {
        tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "no run listed");
        free(list);
        return NULL;
    }
    return list;
fail:
    fclose(f);
    free(list);
    return NULL;
}

int tnt_batch_open_log(const run *r)
{
    int fd = open(r->log, O_WRONLY | O_CREAT | (r->append ? O_APPEND : O_TRUNC), 0666);
    if (fd < 0)
        tnt_failf(PROG, r->log, "cannot write the run's log: %s", strerror(errno));
    return fd;
}

void tnt_batch_redirect(int fd, int saved[2])
{
    saved[0] = saved[1] = -1;
    if (fd < 0)
        return;
    fflush(stdout);
    fflush(stderr);
    saved[0] = dup(1);
    saved[1] = dup(2);
    dup2(fd, 1);
    dup2(fd, 2);
}

void tnt_batch_restore(int saved[2])
{
    if (saved[0] < 0)
        return;
    fflush(stdout);
    fflush(stderr);
    dup2(saved[0], 1);
    dup2(saved[1], 2);
    close(saved[0]);
    close(saved[1]);
    saved[0] = saved[1] = -1;
}

/* runs one listed command, its output to its log when it names one */
static int run_one(run *r)
{
    int fd = -1, saved[2], status;
    if (r->log && (fd = tnt_batch_open_log(r)) < 0)
        return 1;
    tnt_batch_redirect(fd, saved);
    if (fd >= 0)
        close(fd);
    status = tnt_command_find(r->argv[0])->run(r->argc, r->argv);
    tnt_batch_restore(saved);
    return status;
}

int tnt_cmd_batch(int argc, char **argv)
{
    const char *pos[1];
    long threads = 0;
    int shared = 0, threads_given = 0;
    const tnt_opt opts[] = {
        {"shared", 0, TNT_OPT_FLAG, &shared, 0, 0, NULL},
        {"threads", 0, TNT_OPT_INT, &threads, 0, 4096, &threads_given},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    int npos, rc, n, k, rank = tnt_mpi_rank(), size = tnt_mpi_size(), status = 0;
    entry *list;
    tn_error err;
    run r;
    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a LIST file");
    if (threads_given && !shared)
        return tnt_opts_error(PROG, "--threads is the shared lanes' (--shared); each run of a "
                              "list without it takes its own --threads");
    /* one process's threads share the lanes: MPI ranks would each run the whole list */
    if (shared && size > 1)
        return tnt_mpi_leader() ? tnt_opts_error(PROG, "--shared runs in one process: under "
                                                 "mpirun leave it out (each rank then takes "
                                                 "whole runs)") : 2;
    tn_error_clear(&err);
    list = read_list(pos[0], &n, &err);
    if (!tnt_mpi_all(list != NULL)) { /* every rank reads the list; a bad one stops all */
        free(list);
        return list || !tnt_mpi_leader() ? 1 : tnt_fail(PROG, &err);
    }
    if (shared) {
        status = tnt_batch_shared(pos[0], list, n, (int)threads);
        free(list);
        return status;
    }
    if (size > 1 && tnt_mpi_leader())
        printf("batch: %d runs over %d MPI ranks (%s), run k on rank k mod %d\n", n, size,
               tnt_mpi_name(), size);
    tnt_mpi_alone(1); /* each run by itself: its command sees one rank */
    for (k = rank; k < n && status == 0; k += size) {
        /* checked by read_list */
        tnt_batch_parse_line(pos[0], list[k].line, list[k].text, &r, &err);
        printf("batch: ");
        if (size > 1)
            printf("rank %d: ", rank);
        printf("line %d: %s%s%s\n", r.line, r.argv[0], r.log ? " -> " : "",
               r.log ? r.log : "");
        fflush(stdout);
        status = run_one(&r);
        if (status)
            fprintf(stderr, "batch: line %d (%s) ended with status %d%s\n", r.line, r.argv[0],
                    status, k + size < n ? "; this rank starts no more" : "");
    }
    tnt_mpi_alone(0);
    free(list);
    return status;
}
