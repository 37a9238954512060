/* tentou evolve SCENARIO [--ranges FILE] [--ga FILE] [--pop N] [--gens N] [--seed S]
 *               [--threads N] -o DIR [--resume]          (or: tentou evolve --resume DIR)
 * Evolves the reflex keyframe that minimises the damage of the scenario's fall (the paper's
 * GA), with a checkpoint after every generation so that a killed run resumes bit-identically.
 * The folder's files are described in docs/evolve.md. */
#include "tools.h"
#include "progress.h"
#include "cmd_evolve.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char usage[] =
    "usage: tentou evolve SCENARIO [--ranges FILE] [--ga FILE] [--pop N] [--gens N]\n"
    "                     [--seed S] [--threads N] -o DIR [--resume]\n"
    "       tentou evolve --resume DIR [--threads N] [--gens N]\n"
    "  Evolves the reflex (kp and target angle of every DOF) that minimises the damage D of\n"
    "  the scenario's fall. Writes into DIR: fitness.csv (one row per generation), best.yaml\n"
    "  and initial-best.yaml (keyframes for 'tentou fall --keyframe'), best/ and\n"
    "  initial-best/ (trajectory.csv, report.yaml, trajectory.bvh), summary.yaml, and\n"
    "  checkpoint.ga after every generation. Ctrl-C saves and stops (exit status 130).\n"
    "  --ranges FILE   joint-range table replacing the scenario's\n"
    "  --ga FILE       GA parameters (YAML, docs/evolve.md); the options below override it\n"
    "  --pop N         population (default 30)\n"
    "  --gens N        generations after the initial one (default 500)\n"
    "  --seed S        random seed, a non-negative integer (default 1)\n"
    "  --threads N     evaluation threads, 0 = all cores (default 0); results never depend on it\n"
    "  -o DIR          output folder (created if missing; refused if it holds another run)\n"
    "  --resume        continue the run in DIR from its checkpoint, with the options it was\n"
    "                  started with (options given now override them)\n";

/* set by SIGINT/SIGTERM: the GA stops after the generation being evaluated */
static volatile sig_atomic_t stop_flag;
static volatile sig_atomic_t stop_signal;

static void on_signal(int sig)
{
    stop_flag = 1;
    stop_signal = sig;
}

static int parse_int(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* ---- options: the command line, on resume after the options the run was started with ---- */

typedef struct options {
    const char *scenario, *ranges, *ga_file, *dir;
    const char *pop, *gens, *seed, *threads; /* as given; NULL: not given */
    int resume;
} options;

/* 0 ok, 1 --help printed, 2 usage error printed */
static int parse_options(int argc, char **argv, options *o, int from_file)
{
    int i;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 1;
        } else if (!strcmp(a, "--resume")) {
            o->resume = 1;
            /* "--resume DIR": the folder, unless DIR is missing or looks like an option */
            if (!o->dir && i + 1 < argc && argv[i + 1][0] != '-' && !from_file) {
                struct stat st;
                if (stat(argv[i + 1], &st) == 0 && S_ISDIR(st.st_mode))
                    o->dir = argv[++i];
            }
        } else if (!strcmp(a, "--ranges") || !strcmp(a, "--ga") || !strcmp(a, "--pop") ||
                   !strcmp(a, "--gens") || !strcmp(a, "--seed") || !strcmp(a, "--threads") ||
                   !strcmp(a, "-o")) {
            const char **slot = !strcmp(a, "--ranges") ? &o->ranges
                              : !strcmp(a, "--ga")     ? &o->ga_file
                              : !strcmp(a, "--pop")    ? &o->pop
                              : !strcmp(a, "--gens")   ? &o->gens
                              : !strcmp(a, "--seed")   ? &o->seed
                              : !strcmp(a, "--threads") ? &o->threads : &o->dir;
            if (i + 1 >= argc)
                return tnt_usage_error("evolve", "option %s needs a value", a);
            if (slot == &o->dir && from_file)
                i++; /* the folder is where the file was found */
            else
                *slot = argv[++i];
        } else if (a[0] == '-' && a[1] != '\0') {
            return tnt_usage_error("evolve", "unknown option '%s'", a);
        } else if (!o->scenario || from_file) {
            o->scenario = a;
        } else {
            return tnt_usage_error("evolve", "unexpected argument '%s'", a);
        }
    }
    return 0;
}

/* GA parameters: defaults, then the --ga file, then the options */
static int resolve_params(const options *o, tn_ga_params *p)
{
    tn_error err;
    long v;
    tn_ga_params_default(p);
    p->threads = 0; /* the command uses every core unless told otherwise */
    tn_error_clear(&err);
    if (o->ga_file && tn_ga_params_load(p, o->ga_file, &err) != TN_OK)
        return tnt_fail(&err);
    if (o->pop) {
        if (parse_int(o->pop, 2, TN_GA_MAX_POPULATION, &v))
            return tnt_usage_error("evolve", "--pop '%s' is not an integer from 2 to 100000",
                                   o->pop);
        p->population = (int)v;
    }
    if (o->gens) {
        if (parse_int(o->gens, 0, INT_MAX, &v))
            return tnt_usage_error("evolve", "--gens '%s' is not a non-negative integer",
                                   o->gens);
        p->generations = (int)v;
    }
    if (o->seed) {
        char *end;
        unsigned long long s;
        errno = 0;
        s = strtoull(o->seed, &end, 10);
        if (end == o->seed || *end != '\0' || errno || o->seed[0] == '-')
            return tnt_usage_error("evolve", "--seed '%s' is not a non-negative integer",
                                   o->seed);
        p->seed = (uint64_t)s;
    }
    if (o->threads) {
        if (parse_int(o->threads, 0, 4096, &v))
            return tnt_usage_error("evolve", "--threads '%s' is not an integer from 0 to 4096",
                                   o->threads);
        p->threads = (int)v;
    }
    return 0;
}

/* ---- run.args: the options a run was started with, paths made absolute ---- */

/* path made absolute against the working folder (left as it is if that fails) */
static const char *absolute(const char *path, char *buf, size_t size)
{
    char cwd[PATH_MAX];
    if (path[0] == '/' || !getcwd(cwd, sizeof cwd) ||
        snprintf(buf, size, "%s/%s", cwd, path) >= (int)size)
        return path;
    return buf;
}

static int write_args(const char *dir, const options *o, tn_error *err)
{
    char path[1024], temp[1100], abs[PATH_MAX + 1024];
    const char *names[] = {"--ranges", "--ga", "--pop", "--gens", "--seed", "--threads"};
    const char *vals[6];
    FILE *f;
    int i;
    vals[0] = o->ranges, vals[1] = o->ga_file, vals[2] = o->pop, vals[3] = o->gens;
    vals[4] = o->seed, vals[5] = o->threads;
    for (i = 0; i < 6; i++)
        if ((vals[i] && strchr(vals[i], '\n')) || strchr(o->scenario, '\n')) {
            tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "an argument holds a newline");
            return -1;
        }
    tnt_join(path, sizeof path, dir, "run.args");
    if (!(f = tnt_atomic_open(path, temp, sizeof temp, err)))
        return -1;
    fprintf(f, "%s\n", absolute(o->scenario, abs, sizeof abs));
    for (i = 0; i < 6; i++) {
        if (!vals[i])
            continue;
        fprintf(f, "%s\n%s\n", names[i], i < 2 ? absolute(vals[i], abs, sizeof abs) : vals[i]);
    }
    return tnt_atomic_close(f, temp, path, err);
}

/* reads DIR/run.args into a NULL-terminated vector of lines (in *buf, freed by the caller);
 * returns the count, 0 when the file is absent, -1 on error (printed) */
static int read_args(const char *dir, char **buf, char **argv, int max)
{
    char path[1024];
    FILE *f;
    long n;
    int argc = 0;
    char *p;
    *buf = NULL;
    tnt_join(path, sizeof path, dir, "run.args");
    if (!(f = fopen(path, "rb")))
        return errno == ENOENT ? 0 : -1;
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || n > 65536 || fseek(f, 0, SEEK_SET) ||
        !(*buf = malloc((size_t)n + 1)) || fread(*buf, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        fprintf(stderr, "tentou evolve: %s: cannot read the run's options\n", path);
        return -1;
    }
    fclose(f);
    (*buf)[n] = '\0';
    for (p = *buf; *p && argc < max - 1;) {
        char *nl = strchr(p, '\n');
        if (nl)
            *nl = '\0';
        argv[argc++] = p;
        if (!nl)
            break;
        p = nl + 1;
    }
    argv[argc] = NULL;
    return argc;
}

/* ---- the per-generation callback: fitness.csv row, initial best, checkpoint, progress ---- */

typedef struct run_ctx {
    tn_ga *ga;
    const tn_scenario *sc;
    const tn_ga_params *params;
    tnt_evolve_paths paths;
    FILE *csv;
    tnt_progress progress;
    tn_error err;
    int failed;
} run_ctx;

static int on_generation(const tn_ga_progress *g, void *user)
{
    run_ctx *r = user;
    if (g->generation == 0) {
        double genes[2 * TN_MAX_DOFS];
        double fit = tn_ga_best(r->ga, genes);
        if (tnt_evolve_write_genome(r->paths.init_genes, r->sc, r->params, genes, fit,
                                    &r->err) != 0 ||
            tnt_evolve_write_keyframe(r->paths.init_yaml, r->sc, genes, fit,
                                      "best of generation 0", r->params, &r->err) != 0) {
            r->failed = 1;
            return 1;
        }
    }
    /* the row first, then the checkpoint: a checkpoint at generation g always has the rows
     * 0 .. g before it, and a resume drops any row past g */
    fprintf(r->csv, "%d,%.17g,%.17g,%.17g,%.17g,%ld,%.3f\n", g->generation, g->best, g->mean,
            g->worst, g->std, g->evaluations, g->seconds);
    if (fflush(r->csv) != 0 || ferror(r->csv)) {
        tn_error_set(&r->err, TN_ERR_IO, r->paths.csv, 0, 0, "cannot append a row");
        r->failed = 1;
        return 1;
    }
    if (tn_ga_save(r->ga, r->paths.checkpoint, &r->err) != TN_OK) {
        r->failed = 1;
        return 1;
    }
    tnt_progress_update(&r->progress, g);
    return 0;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

#define MAX_ARGS 64

int tnt_cmd_evolve(int argc, char **argv)
{
    static tn_scenario sc;
    char *args_buf = NULL, *stored[MAX_ARGS];
    options o;
    tn_ga_params params;
    tn_ga_problem problem;
    tn_ga_run_opts ropts;
    tn_fitness *fit = NULL;
    run_ctx r;
    tn_error err;
    int rc, nstored = 0, workers, resumed = 0, status = 1;
    struct sigaction sa, old_int, old_term;

    memset(&o, 0, sizeof o);
    if ((rc = parse_options(argc - 1, argv + 1, &o, 0)) != 0)
        return rc == 1 ? 0 : rc;
    if (o.resume && o.dir) {
        /* the run's own options first, so that those given now override them */
        options now = o;
        nstored = read_args(o.dir, &args_buf, stored, MAX_ARGS);
        if (nstored < 0)
            return 1;
        if (nstored > 0) {
            memset(&o, 0, sizeof o);
            o.dir = now.dir;
            if ((rc = parse_options(nstored, stored, &o, 1)) != 0) {
                free(args_buf);
                return rc == 1 ? 0 : rc;
            }
            o.resume = 1;
            if (now.scenario)
                o.scenario = now.scenario;
#define OVERRIDE(x) if (now.x) o.x = now.x
            OVERRIDE(ranges);
            OVERRIDE(ga_file);
            OVERRIDE(pop);
            OVERRIDE(gens);
            OVERRIDE(seed);
            OVERRIDE(threads);
#undef OVERRIDE
        }
    }
    if (!o.dir) {
        free(args_buf);
        return tnt_usage_error("evolve", "%s", "needs an output folder: -o DIR (or --resume DIR)");
    }
    if (!o.scenario) {
        free(args_buf);
        return tnt_usage_error("evolve", "%s", o.resume ? "the folder holds no run.args: give "
                               "the SCENARIO and options of the run" : "needs a SCENARIO file");
    }
    if ((rc = resolve_params(&o, &params)) != 0) {
        free(args_buf);
        return rc;
    }

    memset(&r, 0, sizeof r);
    tn_error_clear(&err);
    tnt_evolve_paths_init(&r.paths, o.dir);
    /* never start over a run's folder: its checkpoint and results are good data */
    if (!o.resume && (exists(r.paths.checkpoint) || exists(r.paths.csv))) {
        fprintf(stderr, "tentou evolve: %s already holds a run (%s); continue it with --resume "
                        "or choose another folder\n", o.dir,
                exists(r.paths.checkpoint) ? "checkpoint.ga" : "fitness.csv");
        free(args_buf);
        return 2;
    }
    if (tn_scenario_load(&sc, o.scenario, o.ranges, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK) {
        free(args_buf);
        return tnt_fail(&err);
    }
    workers = params.threads;
    if (workers == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        workers = n < 1 ? 1 : (int)n;
    }
    if (workers > params.population)
        workers = params.population;
    if (tn_fitness_new(&fit, &sc, workers, &err) != TN_OK) {
        free(args_buf);
        return tnt_fail(&err);
    }
    tn_fitness_problem(fit, NULL, &problem); /* the checkpoint checks the parameters itself */
    if (tn_ga_new(&r.ga, &problem, &params, &err) != TN_OK) {
        rc = tnt_fail(&err);
        goto out;
    }
    r.sc = &sc;
    r.params = &params;

    /* resume: the checkpoint must load before anything in the folder is touched */
    if (o.resume && exists(r.paths.checkpoint)) {
        if (tn_ga_load(r.ga, r.paths.checkpoint, &err) != TN_OK) {
            tnt_fail(&err);
            if (strstr(err.message, "another problem"))
                fprintf(stderr, "tentou evolve: the run in %s was made with another scenario or "
                                "range table (its options are in run.args)\n", o.dir);
            fprintf(stderr, "tentou evolve: nothing in %s was changed\n", o.dir);
            goto out;
        }
        resumed = 1;
        if (tnt_evolve_check_genome(r.paths.init_genes, &sc, &params, NULL, NULL, &err) != 0) {
            tnt_fail(&err);
            fprintf(stderr, "tentou evolve: nothing in %s was changed\n", o.dir);
            goto out;
        }
        if (tnt_evolve_rebuild_csv(r.paths.csv, tn_ga_generation(r.ga), &err) != 0) {
            tnt_fail(&err);
            goto out;
        }
    } else {
        if (tnt_make_dir(o.dir, &err) != 0 || tnt_evolve_new_csv(r.paths.csv, &err) != 0) {
            tnt_fail(&err);
            goto out;
        }
        if (o.resume)
            fprintf(stderr, "tentou evolve: %s has no checkpoint yet; starting from generation "
                            "0\n", o.dir);
    }
    if (!resumed && write_args(o.dir, &o, &err) != 0) {
        tnt_fail(&err);
        goto out;
    }
    if (!(r.csv = fopen(r.paths.csv, "a"))) {
        fprintf(stderr, "tentou evolve: %s: cannot append: %s\n", r.paths.csv, strerror(errno));
        goto out;
    }
    if (resumed)
        fprintf(stderr, "evolve: resuming %s at generation %d of %d\n", o.dir,
                tn_ga_generation(r.ga), params.generations);

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    stop_flag = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    tnt_progress_init(&r.progress, stderr, "damage");
    memset(&ropts, 0, sizeof ropts);
    ropts.stop = &stop_flag;
    ropts.callback = on_generation;
    ropts.callback_user = &r;
    rc = tn_ga_run(r.ga, &ropts, &err);
    tnt_progress_finish(&r.progress);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    fclose(r.csv);
    r.csv = NULL;
    if (r.failed) {
        tnt_fail(&r.err);
        goto out;
    }
    if (rc == TN_GA_STOPPED) {
        fprintf(stderr, "evolve: stopped by signal %d after generation %d of %d; the checkpoint "
                        "is saved: 'tentou evolve --resume %s' continues\n", (int)stop_signal,
                tn_ga_generation(r.ga), params.generations, o.dir);
        status = 128 + (stop_signal ? (int)stop_signal : SIGINT);
        goto out;
    }
    if (rc != TN_OK) {
        tnt_fail(&err);
        goto out;
    }
    status = tnt_evolve_finish(&r.paths, &sc, o.scenario, o.ranges, r.ga, &params) ? 1 : 0;
out:
    if (r.csv)
        fclose(r.csv);
    tn_ga_free(r.ga);
    tn_fitness_free(fit);
    free(args_buf);
    return status;
}
