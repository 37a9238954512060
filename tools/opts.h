/* The command-line option parser of every tentou subcommand and of tentou-view.
 *
 * Options are `--name value`, `--name=value` or `-a value` for a one-letter alias; a flag
 * takes no value. `--help` and `-h` print the usage. `--` ends the options. Anything else is
 * a positional argument. Errors name the command and the option, in the programs' one error
 * format with the --help hint after it: "tentou fall: error: unknown option '--foo'",
 * "option --ranges needs a value", "--pop: '0' is not an integer in [2, 100000]". */
#ifndef TENTOU_OPTS_H
#define TENTOU_OPTS_H

typedef enum tnt_opt_kind {
    TNT_OPT_FLAG,   /* no value; *(int *)out = 1 */
    TNT_OPT_STRING, /* *(const char **)out = the value */
    TNT_OPT_INT,    /* *(long *)out = the value, checked against [min, max] */
    TNT_OPT_DOUBLE, /* *(double *)out = the value, finite, checked against [min, max] */
    TNT_OPT_LIST    /* repeatable: the values go to (const char **)out, at most max of them,
                     * and *seen counts them (seen is required) */
} tnt_opt_kind;

typedef struct tnt_opt {
    const char *name; /* the long name without its dashes: "ranges" */
    char alias;       /* a one-letter alias ('o' for -o), or 0 */
    tnt_opt_kind kind;
    void *out;         /* where the value goes (see tnt_opt_kind) */
    double min, max;   /* the allowed range of an INT or DOUBLE */
    int *seen;         /* set to 1 when the option was given (a LIST: the count); may be NULL */
} tnt_opt;

/* The result of tnt_opts_parse. */
enum { TNT_OPTS_OK = 0, TNT_OPTS_HELP = 1, TNT_OPTS_BAD = 2 };

/* Parses argv[1 .. argc-1] (argv[0] is the command's name) against opts, a table ended by an
 * entry whose name is NULL. Positional arguments go to pos, at most maxpos of them, their
 * count to *npos. On --help prints usage to stdout and returns TNT_OPTS_HELP; on a bad option
 * prints "PROG: error: message" and "(see 'PROG --help')" to stderr and returns TNT_OPTS_BAD, where
 * PROG is prog (e.g. "tentou fall" or "tentou-view"). Returns TNT_OPTS_OK otherwise. */
int tnt_opts_parse(const char *prog, const char *usage, const tnt_opt *opts, int argc,
                   char **argv, const char **pos, int maxpos, int *npos);

/* Prints "PROG: error: message" and the --help hint to stderr; returns 2 (a usage error's
 * exit status). */
int tnt_opts_error(const char *prog, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
