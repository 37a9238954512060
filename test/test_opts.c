/* The programs' option parser (tools/opts.c): both value spellings, aliases, flags, lists,
 * --help, and each error named as what it is (unknown option, missing value, range). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "../tools/opts.h"

static const char usage[] = "usage: prog [--name S] [-n N] [--ratio X] [--flag] [--tag T]...\n";

typedef struct parsed {
    const char *name, *tags[3], *pos[2];
    long count;
    double ratio;
    int flag, name_seen, ntag, npos, rc;
    char out[512], err[512]; /* what the parser printed to stdout and stderr */
} parsed;

/* reads what was written to fd since it was redirected to f, then puts fd back */
static void restore(FILE *f, int fd, int saved, char *buf, size_t size)
{
    size_t n;
    fflush(fd == 1 ? stdout : stderr);
    dup2(saved, fd);
    close(saved);
    rewind(f);
    n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
    fclose(f);
}

/* parses a NULL-terminated argument list (argv[0] excluded) into p */
static void parse(parsed *p, ...)
{
    char *argv[16];
    int argc = 1, saved_out, saved_err;
    FILE *out = tmpfile(), *err = tmpfile();
    va_list ap;
    const tnt_opt opts[] = {
        {"name", 0, TNT_OPT_STRING, &p->name, 0, 0, &p->name_seen},
        {"count", 'n', TNT_OPT_INT, &p->count, 1, 100, NULL},
        {"ratio", 0, TNT_OPT_DOUBLE, &p->ratio, 0, 1, NULL},
        {"flag", 'f', TNT_OPT_FLAG, &p->flag, 0, 0, NULL},
        {"tag", 't', TNT_OPT_LIST, p->tags, 0, 3, &p->ntag},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    memset(p, 0, sizeof *p);
    p->count = -1;
    argv[0] = "prog";
    va_start(ap, p);
    while ((argv[argc] = va_arg(ap, char *)) != NULL)
        argc++;
    va_end(ap);
    assert_non_null(out);
    assert_non_null(err);
    fflush(stdout);
    fflush(stderr);
    saved_out = dup(1);
    saved_err = dup(2);
    dup2(fileno(out), 1);
    dup2(fileno(err), 2);
    p->rc = tnt_opts_parse("prog", usage, opts, argc, argv, p->pos, 2, &p->npos);
    restore(out, 1, saved_out, p->out, sizeof p->out);
    restore(err, 2, saved_err, p->err, sizeof p->err);
}

/* the parse failed with a message naming want, and the --help hint */
static void assert_bad(const parsed *p, const char *want)
{
    assert_int_equal(p->rc, TNT_OPTS_BAD);
    if (!strstr(p->err, want))
        fail_msg("expected '%s' in: %s", want, p->err);
    assert_non_null(strstr(p->err, "prog: "));
    assert_non_null(strstr(p->err, "(see 'prog --help')"));
}

static void test_value_spellings(void **state)
{
    parsed p;
    (void)state;
    parse(&p, "--name", "a", "--count", "7", "--ratio=0.25", NULL);
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_string_equal(p.name, "a");
    assert_int_equal(p.name_seen, 1);
    assert_int_equal(p.count, 7);
    assert_true(p.ratio == 0.25);
    parse(&p, "--name=x=y", "-n", "3", NULL); /* only the first '=' separates */
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_string_equal(p.name, "x=y");
    assert_int_equal(p.count, 3);
    parse(&p, "--name=", NULL); /* an empty value is a value */
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_string_equal(p.name, "");
    parse(&p, "--name", "-5", NULL); /* the word after a valued option is its value */
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_string_equal(p.name, "-5");
}

static void test_flags_lists_positionals(void **state)
{
    parsed p;
    (void)state;
    parse(&p, "in.csv", "-f", "--tag", "a", "-t", "b", "--tag=c", "out", NULL);
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_int_equal(p.flag, 1);
    assert_int_equal(p.ntag, 3);
    assert_string_equal(p.tags[0], "a");
    assert_string_equal(p.tags[2], "c");
    assert_int_equal(p.npos, 2);
    assert_string_equal(p.pos[0], "in.csv");
    assert_string_equal(p.pos[1], "out");
    assert_int_equal(p.name_seen, 0);
    assert_null(p.name);
    parse(&p, "--", "--flag", "-", NULL); /* after --, and a lone -, are positional */
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_int_equal(p.flag, 0);
    assert_int_equal(p.npos, 2);
    assert_string_equal(p.pos[0], "--flag");
    assert_string_equal(p.pos[1], "-");
}

static void test_help(void **state)
{
    parsed p;
    (void)state;
    parse(&p, "--count", "5", "--help", NULL);
    assert_int_equal(p.rc, TNT_OPTS_HELP);
    assert_string_equal(p.out, usage);
    assert_string_equal(p.err, "");
    parse(&p, "-h", NULL);
    assert_int_equal(p.rc, TNT_OPTS_HELP);
}

static void test_errors_named(void **state)
{
    parsed p;
    (void)state;
    parse(&p, "--frobnicate", NULL);
    assert_bad(&p, "unknown option '--frobnicate'");
    parse(&p, "-x", NULL);
    assert_bad(&p, "unknown option '-x'");
    parse(&p, "--nam", "a", NULL); /* no prefix matching */
    assert_bad(&p, "unknown option '--nam'");
    parse(&p, "--name", NULL);
    assert_bad(&p, "option --name needs a value");
    parse(&p, "-n", NULL);
    assert_bad(&p, "option -n needs a value");
    parse(&p, "--flag=1", NULL);
    assert_bad(&p, "option --flag takes no value");
    parse(&p, "a", "b", "c", NULL);
    assert_bad(&p, "unexpected argument 'c'");
    parse(&p, "-t", "1", "-t", "2", "-t", "3", "-t", "4", NULL);
    assert_bad(&p, "option --tag is given more than 3 times");
}

static void test_ranges(void **state)
{
    parsed p;
    (void)state;
    parse(&p, "--count", "100", "--ratio", "1", NULL); /* the bounds are inside */
    assert_int_equal(p.rc, TNT_OPTS_OK);
    assert_int_equal(p.count, 100);
    parse(&p, "--count", "0", NULL);
    assert_bad(&p, "--count: '0' is not an integer in [1, 100]");
    parse(&p, "-n", "101", NULL);
    assert_bad(&p, "--count: '101' is not an integer in [1, 100]");
    parse(&p, "--count", "2.5", NULL);
    assert_bad(&p, "--count: '2.5' is not an integer");
    parse(&p, "--count", "99999999999999999999999", NULL);
    assert_bad(&p, "is not an integer in [1, 100]");
    parse(&p, "--count=", NULL);
    assert_bad(&p, "--count: '' is not an integer");
    parse(&p, "--ratio", "1.5", NULL);
    assert_bad(&p, "--ratio: '1.5' is not a number in [0, 1]");
    parse(&p, "--ratio", "nan", NULL);
    assert_bad(&p, "--ratio: 'nan' is not a number");
    parse(&p, "--ratio", "0.5x", NULL);
    assert_bad(&p, "--ratio: '0.5x' is not a number");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_value_spellings),
        cmocka_unit_test(test_flags_lists_positionals),
        cmocka_unit_test(test_help),
        cmocka_unit_test(test_errors_named),
        cmocka_unit_test(test_ranges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
