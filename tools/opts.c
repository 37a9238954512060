/* The option parser shared by every subcommand and tentou-view (see opts.h). */
#include "opts.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tnt_opts_error(const char *prog, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: error: ", prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(see '%s --help')\n", prog);
    return TNT_OPTS_BAD;
}

/* the option an argument names: "--name", "--name=value" or "-a"; NULL when none matches */
static const tnt_opt *find(const tnt_opt *opts, const char *arg, const char **inline_value)
{
    const tnt_opt *o;
    *inline_value = NULL;
    if (arg[1] == '-') {
        const char *name = arg + 2, *eq = strchr(name, '=');
        size_t len = eq ? (size_t)(eq - name) : strlen(name);
        for (o = opts; o->name; o++)
            if (strlen(o->name) == len && !strncmp(o->name, name, len)) {
                *inline_value = eq ? eq + 1 : NULL;
                return o;
            }
        return NULL;
    }
    if (arg[1] && !arg[2])
        for (o = opts; o->name; o++)
            if (o->alias && o->alias == arg[1])
                return o;
    return NULL;
}

static int store(const char *prog, const tnt_opt *o, const char *value)
{
    char *end;
    if (o->kind == TNT_OPT_STRING) {
        *(const char **)o->out = value;
    } else if (o->kind == TNT_OPT_INT) {
        long v = strtol(value, &end, 10);
        if (end == value || *end || (double)v < o->min || (double)v > o->max)
            return tnt_opts_error(prog, "--%s: '%s' is not an integer in [%.0f, %.0f]", o->name,
                                  value, o->min, o->max);
        *(long *)o->out = v;
    } else {
        double v = strtod(value, &end);
        if (end == value || *end || !isfinite(v) || v < o->min || v > o->max)
            return tnt_opts_error(prog, "--%s: '%s' is not a number in [%g, %g]", o->name, value,
                                  o->min, o->max);
        *(double *)o->out = v;
    }
    return TNT_OPTS_OK;
}

int tnt_opts_parse(const char *prog, const char *usage, const tnt_opt *opts, int argc,
                   char **argv, const char **pos, int maxpos, int *npos)
{
    int i, only_positional = 0;
    *npos = 0;
    for (i = 1; i < argc; i++) {
        const char *arg = argv[i], *value;
        const tnt_opt *o;
        if (only_positional || arg[0] != '-' || !arg[1]) {
            if (*npos >= maxpos)
                return tnt_opts_error(prog, "unexpected argument '%s'", arg);
            pos[(*npos)++] = arg;
            continue;
        }
        if (!strcmp(arg, "--")) {
            only_positional = 1;
            continue;
        }
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
            fputs(usage, stdout);
            return TNT_OPTS_HELP;
        }
        o = find(opts, arg, &value);
        if (!o)
            return tnt_opts_error(prog, "unknown option '%s'", arg);
        if (o->kind == TNT_OPT_FLAG) {
            if (value)
                return tnt_opts_error(prog, "option --%s takes no value", o->name);
            *(int *)o->out = 1;
        } else {
            if (!value) {
                if (i + 1 >= argc)
                    return tnt_opts_error(prog, "option %s needs a value", arg);
                value = argv[++i];
            }
            if (o->kind == TNT_OPT_LIST) {
                if (*o->seen >= (int)o->max)
                    return tnt_opts_error(prog, "option --%s is given more than %.0f times",
                                          o->name, o->max);
                ((const char **)o->out)[(*o->seen)++] = value;
                continue;
            }
            if (store(prog, o, value) != TNT_OPTS_OK)
                return TNT_OPTS_BAD;
        }
        if (o->seen)
            *o->seen = 1;
    }
    return TNT_OPTS_OK;
}
