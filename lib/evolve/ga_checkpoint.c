/* GA checkpoints: the complete state as a line-oriented text file, doubles as hex floats
 * (%a) so they round-trip exactly, closed by an FNV-1a checksum of everything before it.
 *
 *   tentou-ga-checkpoint 1
 *   fingerprint <16 hex>          the caller's problem hash
 *   bounds <16 hex>               our hash of gene count, bounds, log flags
 *   population 30                 \
 *   ngene 42                       |
 *   ...                            | search parameters (generations, threads: informative)
 *   seed 1                        /
 *   generation 17                 generations completed
 *   evaluations 511
 *   seconds <hex float>
 *   best <fitness> <ngene genes>  best genome seen, search coordinates
 *   ind <i> <fitness> <genes>     one line per individual, i = 0 .. population-1
 *   checksum <16 hex>             FNV-1a 64 of every byte before this line
 *
 * Loading parses into fresh buffers and touches the GA only once everything has checked. */
#include "ga_internal.h"

#include <errno.h>
#include <stdarg.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAGIC "tentou-ga-checkpoint"
#define MAX_FILE_BYTES ((long)1 << 30)

/* ---- writing ---- */

/* a growable text buffer: the file is built in memory so the checksum covers it exactly */
typedef struct text {
    char *s;
    size_t len, cap;
    int failed; /* out of memory */
} text;

static void put(text *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void put(text *t, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (t->failed)
        return;
    for (;;) {
        va_start(ap, fmt);
        n = vsnprintf(t->s ? t->s + t->len : NULL, t->s ? t->cap - t->len : 0, fmt, ap);
        va_end(ap);
        if (n < 0) {
            t->failed = 1;
            return;
        }
        if (t->s && t->len + (size_t)n < t->cap) {
            t->len += (size_t)n;
            return;
        }
        {
            size_t cap = (t->cap ? t->cap * 2 : 4096) + (size_t)n + 1;
            char *s = realloc(t->s, cap);
            if (!s) {
                t->failed = 1;
                return;
            }
            t->s = s;
            t->cap = cap;
        }
    }
}

static void put_genes(text *t, const double *x, int n)
{
    int j;
    for (j = 0; j < n; j++)
        put(t, " %a", x[j]);
    put(t, "\n");
}

static void build(const tn_ga *ga, text *t)
{
    const tn_ga_params *p = &ga->par;
    int i;
    put(t, "%s %d\n", MAGIC, TN_GA_CHECKPOINT_VERSION);
    put(t, "fingerprint %016" PRIx64 "\n", ga->fingerprint);
    put(t, "bounds %016" PRIx64 "\n", ga->bounds_hash);
    put(t, "population %d\nngene %d\ngenerations %d\ntournament %d\ncrossover %d\n",
        ga->pop, ga->ngene, p->generations, p->tournament, p->crossover);
    put(t, "sbx_eta %a\nblx_alpha %a\ncrossover_prob %a\nmutation_eta %a\nmutation_prob %a\n",
        p->sbx_eta, p->blx_alpha, p->crossover_prob, p->mutation_eta, p->mutation_prob);
    put(t, "elites %d\nthreads %d\nseed %" PRIu64 "\n", p->elites, p->threads, p->seed);
    put(t, "generation %d\nevaluations %ld\nseconds %a\n", ga->generation, ga->evaluations,
        ga->seconds);
    put(t, "best %a", ga->best_fit);
    put_genes(t, ga->best_genes, ga->ngene);
    for (i = 0; i < ga->pop; i++) {
        put(t, "ind %d %a", i, ga->fit[i]);
        put_genes(t, ga->genes + (size_t)i * ga->ngene, ga->ngene);
    }
    if (!t->failed)
        put(t, "checksum %016" PRIx64 "\n", tn_ga_hash(TN_GA_HASH_INIT, t->s, t->len));
}

tn_status tn_ga_save(const tn_ga *ga, const char *path, tn_error *err)
{
    text t = {NULL, 0, 0, 0};
    tn_atomic_file out;
    tn_status st;
    if (!ga || !path || !path[0])
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA checkpoint: no GA or no path");
    if (ga->generation < 0)
        return tn_error_set(err, TN_ERR_ARG, path, 0, 0,
                            "GA checkpoint: nothing to save before the first generation");
    build(ga, &t);
    if (t.failed) {
        free(t.s);
        return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "GA checkpoint: out of memory");
    }
    if ((st = tn_atomic_open(&out, path, err)) == TN_OK) {
        fwrite(t.s, 1, t.len, out.fp); /* a short write sets the stream's error: commit fails */
        st = tn_atomic_commit(&out, err);
    }
    free(t.s);
    return st;
}

/* ---- reading ---- */

typedef struct reader {
    const char *path;
    char *s;      /* the file, NUL-terminated at the start of the checksum line */
    char *p;      /* read position */
    int line;     /* 1-based line of p */
    tn_error *err;
} reader;

static tn_status fail(reader *r, tn_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static tn_status fail(reader *r, tn_status code, const char *fmt, ...)
{
    char msg[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return tn_error_set(r->err, code, r->path, r->line, 0, "GA checkpoint: %s", msg);
}

/* consumes "k " at the read position; 0 when the line has another key */
static int key(reader *r, const char *k)
{
    size_t n = strlen(k);
    if (strncmp(r->p, k, n) != 0 || r->p[n] != ' ')
        return 0;
    r->p += n + 1;
    return 1;
}

static int end_line(reader *r)
{
    if (*r->p != '\n')
        return 0;
    r->p++;
    r->line++;
    return 1;
}

/* the next space-separated field: strtod-style number (hex floats, inf) */
static int read_double(reader *r, double *x)
{
    char *end;
    if (*r->p == ' ')
        r->p++;
    if (*r->p == ' ' || *r->p == '\n' || *r->p == '\0')
        return 0;
    *x = strtod(r->p, &end);
    if (end == r->p || (*end != ' ' && *end != '\n'))
        return 0;
    r->p = end;
    return 1;
}

static int read_long(reader *r, long *x)
{
    char *end;
    if (*r->p == ' ')
        r->p++;
    if (!(*r->p == '-' || (*r->p >= '0' && *r->p <= '9')))
        return 0;
    errno = 0;
    *x = strtol(r->p, &end, 10);
    if (errno || (*end != ' ' && *end != '\n'))
        return 0;
    r->p = end;
    return 1;
}

/* exactly 16 lowercase hex digits (unsigned decimal when dec is set) ending the line */
static int read_u64(reader *r, uint64_t *x, int dec)
{
    char *end;
    char c = *r->p;
    if (!((c >= '0' && c <= '9') || (!dec && c >= 'a' && c <= 'f')))
        return 0;
    errno = 0;
    *x = (uint64_t)strtoull(r->p, &end, dec ? 10 : 16);
    if (errno || (!dec && end - r->p != 16) || *end != '\n')
        return 0;
    r->p = end;
    return 1;
}

static tn_status line_long(reader *r, const char *k, long *x)
{
    if (!key(r, k) || !read_long(r, x) || !end_line(r))
        return fail(r, TN_ERR_PARSE, "expected '%s <integer>'", k);
    return TN_OK;
}

static tn_status line_double(reader *r, const char *k, double *x)
{
    if (!key(r, k) || !read_double(r, x) || !end_line(r))
        return fail(r, TN_ERR_PARSE, "expected '%s <number>'", k);
    return TN_OK;
}

static tn_status line_u64(reader *r, const char *k, uint64_t *x, int dec)
{
    if (!key(r, k) || !read_u64(r, x, dec) || !end_line(r))
        return fail(r, TN_ERR_PARSE, "expected '%s <%s>'", k,
                    dec ? "unsigned integer" : "16 hex digits");
    return TN_OK;
}

/* a search parameter recorded in the file (on the line just read) must equal this run's */
static tn_status same_long(reader *r, const char *k, long want)
{
    long have = 0;
    tn_status st = line_long(r, k, &have);
    if (st != TN_OK || have == want)
        return st;
    r->line--;
    return fail(r, TN_ERR_ARG, "it was made with %s %ld, this run has %ld", k, have, want);
}

static tn_status same_double(reader *r, const char *k, double want)
{
    double have = 0.0;
    tn_status st = line_double(r, k, &have);
    if (st != TN_OK || have == want)
        return st;
    r->line--;
    return fail(r, TN_ERR_ARG, "it was made with %s %.17g, this run has %.17g", k, have, want);
}

/* reads the whole file; *out (NUL-terminated) is the caller's to free */
static tn_status slurp(const char *path, char **out, long *len, tn_error *err)
{
    FILE *f = fopen(path, "rb");
    char *s;
    long n;
    *out = NULL;
    if (!f)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "GA checkpoint: cannot open: %s",
                            strerror(errno));
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "GA checkpoint: cannot size the file: %s",
                            strerror(errno));
    }
    if (n > MAX_FILE_BYTES) {
        fclose(f);
        return tn_error_set(err, TN_ERR_IO, path, 0, 0,
                            "GA checkpoint: file too large (%ld bytes)", n);
    }
    s = malloc((size_t)n + 1);
    if (!s) {
        fclose(f);
        return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "GA checkpoint: out of memory");
    }
    if (fread(s, 1, (size_t)n, f) != (size_t)n) {
        int e = ferror(f) ? errno : 0;
        fclose(f);
        free(s);
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "GA checkpoint: read error: %s",
                            e ? strerror(e) : "the file ended early");
    }
    fclose(f);
    s[n] = '\0';
    *out = s;
    *len = n;
    return TN_OK;
}

/* finds "checksum <hex>" as the last line and checks it against every byte before it */
static tn_status check_sum(reader *r, long len)
{
    char *last, *end;
    uint64_t want;
    if (len == 0)
        return fail(r, TN_ERR_PARSE, "the file is empty");
    if ((long)strlen(r->s) != len)
        return fail(r, TN_ERR_PARSE, "the file contains a NUL byte (corrupt)");
    if (r->s[len - 1] != '\n')
        return fail(r, TN_ERR_PARSE, "the file is truncated (no final checksum line)");
    r->s[len - 1] = '\0';
    last = strrchr(r->s, '\n');
    last = last ? last + 1 : r->s;
    r->s[len - 1] = '\n';
    if (strncmp(last, "checksum ", 9) != 0)
        return fail(r, TN_ERR_PARSE, "the file is truncated (no final checksum line)");
    errno = 0;
    want = (uint64_t)strtoull(last + 9, &end, 16);
    if (errno || end - (last + 9) != 16 || *end != '\n')
        return fail(r, TN_ERR_PARSE, "the checksum line is malformed (corrupt file)");
    if (tn_ga_hash(TN_GA_HASH_INIT, r->s, (size_t)(last - r->s)) != want)
        return fail(r, TN_ERR_PARSE, "checksum mismatch: the file is corrupt");
    *last = '\0'; /* the parser stops where the checksum starts */
    return TN_OK;
}

/* the state read from a file, committed to the GA only when all of it checked */
typedef struct loaded {
    long generation, evaluations;
    double seconds, best_fit;
    double *best;  /* (ngene) */
    double *genes; /* (pop x ngene) */
    double *fit;   /* (pop) */
} loaded;

/* "<fitness> <ngene genes>\n" in search coordinates, inside the bounds */
static tn_status read_genome(reader *r, const tn_ga *ga, double *f, double *x, const char *what)
{
    int j;
    if (!read_double(r, f) || isnan(*f) || *f == -INFINITY)
        return fail(r, TN_ERR_PARSE, "%s: expected a fitness (a number or inf)", what);
    for (j = 0; j < ga->ngene; j++)
        if (!read_double(r, &x[j]))
            return fail(r, TN_ERR_PARSE, "%s: expected %d genes, found %d", what, ga->ngene, j);
    if (!end_line(r))
        return fail(r, TN_ERR_PARSE, "%s: more than %d genes", what, ga->ngene);
    for (j = 0; j < ga->ngene; j++)
        if (!(x[j] >= ga->lo[j] && x[j] <= ga->hi[j])) {
            r->line--;
            return fail(r, TN_ERR_SCHEMA, "%s: gene %d (%.17g) is outside its bounds", what, j,
                        x[j]);
        }
    return TN_OK;
}

static tn_status parse(reader *r, const tn_ga *ga, loaded *L)
{
    const tn_ga_params *p = &ga->par;
    long version, v, i;
    uint64_t h;
    double d;
    tn_status st;
    char what[40];

    if (!key(r, MAGIC) || !read_long(r, &version) || !end_line(r))
        return fail(r, TN_ERR_PARSE, "not a tentou GA checkpoint");
    if (version != TN_GA_CHECKPOINT_VERSION) {
        r->line--;
        return fail(r, TN_ERR_SCHEMA, "format version %ld, this program reads version %d",
                    version, TN_GA_CHECKPOINT_VERSION);
    }
    if ((st = line_u64(r, "fingerprint", &h, 0)) != TN_OK)
        return st;
    if (h != ga->fingerprint) {
        r->line--;
        return fail(r, TN_ERR_SCHEMA,
                    "it belongs to another problem (fingerprint %016" PRIx64
                    ", this problem has %016" PRIx64 ")", h, ga->fingerprint);
    }
    if ((st = line_u64(r, "bounds", &h, 0)) != TN_OK)
        return st;
    if (h != ga->bounds_hash) {
        r->line--;
        return fail(r, TN_ERR_SCHEMA, "it was made with other gene bounds or log scales");
    }
    if ((st = same_long(r, "population", ga->pop)) != TN_OK ||
        (st = same_long(r, "ngene", ga->ngene)) != TN_OK ||
        (st = line_long(r, "generations", &v)) != TN_OK || /* may differ: extends a run */
        (st = same_long(r, "tournament", p->tournament)) != TN_OK ||
        (st = same_long(r, "crossover", p->crossover)) != TN_OK ||
        (st = same_double(r, "sbx_eta", p->sbx_eta)) != TN_OK ||
        (st = same_double(r, "blx_alpha", p->blx_alpha)) != TN_OK ||
        (st = same_double(r, "crossover_prob", p->crossover_prob)) != TN_OK ||
        (st = same_double(r, "mutation_eta", p->mutation_eta)) != TN_OK ||
        (st = same_double(r, "mutation_prob", p->mutation_prob)) != TN_OK ||
        (st = same_long(r, "elites", p->elites)) != TN_OK ||
        (st = line_long(r, "threads", &v)) != TN_OK) /* no effect on the results */
        return st;
    if ((st = line_u64(r, "seed", &h, 1)) != TN_OK)
        return st;
    if (h != p->seed) {
        r->line--;
        return fail(r, TN_ERR_ARG, "it was made with seed %" PRIu64 ", this run has %" PRIu64, h,
                    p->seed);
    }
    if ((st = line_long(r, "generation", &L->generation)) != TN_OK ||
        (st = line_long(r, "evaluations", &L->evaluations)) != TN_OK ||
        (st = line_double(r, "seconds", &L->seconds)) != TN_OK)
        return st;
    if (L->generation < 0 || L->generation > INT32_MAX || L->evaluations < ga->pop ||
        !(L->seconds >= 0.0) || !isfinite(L->seconds)) {
        r->line -= 3;
        return fail(r, TN_ERR_SCHEMA, "generation %ld / evaluations %ld / seconds %g are invalid",
                    L->generation, L->evaluations, L->seconds);
    }
    if (!key(r, "best"))
        return fail(r, TN_ERR_PARSE, "expected 'best <fitness> <genes>'");
    if ((st = read_genome(r, ga, &L->best_fit, L->best, "best")) != TN_OK)
        return st;
    for (i = 0; i < ga->pop; i++) {
        snprintf(what, sizeof what, "individual %ld", i);
        if (!key(r, "ind") || !read_long(r, &v) || v != i)
            return fail(r, TN_ERR_PARSE, "expected 'ind %ld <fitness> <genes>'", i);
        if ((st = read_genome(r, ga, &L->fit[i], L->genes + (size_t)i * ga->ngene, what)) != TN_OK)
            return st;
    }
    if (*r->p != '\0')
        return fail(r, TN_ERR_PARSE, "unexpected text after the last individual");
    for (i = 0, d = INFINITY; i < ga->pop; i++)
        if (L->fit[i] < d)
            d = L->fit[i];
    if (L->best_fit > d)
        return fail(r, TN_ERR_SCHEMA, "the best fitness %.17g is worse than an individual's %.17g",
                    L->best_fit, d);
    return TN_OK;
}

tn_status tn_ga_load(tn_ga *ga, const char *path, tn_error *err)
{
    reader r;
    loaded L;
    long len = 0;
    size_t n, pop;
    tn_status st;
    if (!ga || !path)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA checkpoint: no GA or no path");
    n = (size_t)ga->ngene;
    pop = (size_t)ga->pop;
    memset(&r, 0, sizeof r);
    memset(&L, 0, sizeof L);
    r.path = path;
    r.err = err;
    if ((st = slurp(path, &r.s, &len, err)) != TN_OK)
        return st;
    r.p = r.s;
    r.line = 0; /* whole-file checks name no line */
    L.best = malloc(n * sizeof *L.best);
    L.genes = malloc(pop * n * sizeof *L.genes);
    L.fit = malloc(pop * sizeof *L.fit);
    if (!L.best || !L.genes || !L.fit)
        st = tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "GA checkpoint: out of memory");
    else if ((st = check_sum(&r, len)) == TN_OK) {
        r.line = 1;
        st = parse(&r, ga, &L);
    }
    if (st == TN_OK) {
        /* everything checked: commit */
        ga->generation = (int)L.generation;
        ga->evaluations = L.evaluations;
        ga->seconds = L.seconds;
        ga->best_fit = L.best_fit;
        memcpy(ga->best_genes, L.best, n * sizeof *L.best);
        memcpy(ga->genes, L.genes, pop * n * sizeof *L.genes);
        memcpy(ga->fit, L.fit, pop * sizeof *L.fit);
    }
    free(L.best);
    free(L.genes);
    free(L.fit);
    free(r.s);
    return st;
}
