/* tentou evolve SCENARIO [--ranges FILE] [--ga FILE] [--pop N] [--gens N] [--seed S]
 *               [--threads N] -o DIR [--resume]          (or: tentou evolve --resume DIR)
 * Evolves the reflex keyframe that minimises the damage of the scenario's fall (the paper's
 * GA), with a checkpoint after every generation so that a killed run resumes bit-identically.
 * The folder's files are described in docs/evolve.md. One run's steps -- prepare, check, open,
 * a generation's work, end (cmd_evolve.h) -- are also those of each run of `tentou batch
 * --shared` (cmd_batch_shared.c), which only evaluates the falls elsewhere. */
#include "opts.h"
#include "tools.h"
#include "mpi.h"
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
    "  --seed S        random seed, an integer from 0 to 2^53 (default 1)\n"
    "  --threads N     evaluation threads, 0 = all cores (default 0); results never depend on it\n"
    "  -o DIR          output folder (created if missing; refused if it holds another run)\n"
    "  --resume        continue the run in DIR from its checkpoint, with the options it was\n"
    "                  started with (options given now override them)\n";

#define MAX_SEED 9007199254740992.0 /* 2^53: every seed up to it is exact in the range check */

volatile sig_atomic_t tnt_evolve_stop;
static volatile sig_atomic_t stop_signal;

static void on_signal(int sig)
{
    tnt_evolve_stop = 1;
    stop_signal = sig;
}

void tnt_evolve_signals(int on)
{
    static struct sigaction old_int, old_term;
    struct sigaction sa;
    if (!on) {
        sigaction(SIGINT, &old_int, NULL);
        sigaction(SIGTERM, &old_term, NULL);
        return;
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    tnt_evolve_stop = 0;
    stop_signal = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
}

int tnt_evolve_stop_status(void)
{
    return 128 + (stop_signal ? (int)stop_signal : SIGINT);
}

/* ---- options: the command line, on resume after the options the run was started with ---- */

typedef tnt_evolve_opts options;

static int is_folder(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* Parses argv over what *o holds already (so a later parse overrides an earlier one):
 * 0 ok, 1 --help printed, 2 usage error printed. */
static int parse_options(int argc, char **argv, options *o)
{
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &o->ranges, 0, 0, NULL},
        {"ga", 0, TNT_OPT_STRING, &o->ga_file, 0, 0, NULL},
        {"pop", 0, TNT_OPT_INT, &o->pop, 2, TN_GA_MAX_POPULATION, &o->pop_given},
        {"gens", 0, TNT_OPT_INT, &o->gens, 0, INT_MAX, &o->gens_given},
        {"seed", 0, TNT_OPT_INT, &o->seed, 0, MAX_SEED, &o->seed_given},
        {"threads", 0, TNT_OPT_INT, &o->threads, 0, 4096, &o->threads_given},
        {"output", 'o', TNT_OPT_STRING, &o->dir, 0, 0, NULL},
        {"resume", 0, TNT_OPT_FLAG, &o->resume, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    const char *pos[2];
    int npos, rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 2, &npos), first = 0;
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 1 : 2;
    /* "--resume DIR": the folder given as the argument */
    if (o->resume && !o->dir && npos > 0 && is_folder(pos[0]))
        o->dir = pos[first++];
    if (npos - first > 1)
        return tnt_opts_error(PROG, "unexpected argument '%s'", pos[first + 1]);
    if (npos > first)
        o->scenario = pos[first];
    return 0;
}

/* GA parameters: defaults, then the --ga file, then the options */
static int resolve_params(const options *o, tn_ga_params *p)
{
    tn_error err;
    tn_ga_params_default(p);
    p->threads = 0; /* the command uses every core unless told otherwise */
    tn_error_clear(&err);
    if (o->ga_file && tn_ga_params_load(p, o->ga_file, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    if (o->pop_given)
        p->population = (int)o->pop;
    if (o->gens_given)
        p->generations = (int)o->gens;
    if (o->seed_given)
        p->seed = (uint64_t)o->seed;
    if (o->threads_given)
        p->threads = (int)o->threads;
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
    char path[1024], abs[PATH_MAX + 1024];
    const char *names[] = {"--pop", "--gens", "--seed", "--threads"};
    const long vals[] = {o->pop, o->gens, o->seed, o->threads};
    const int given[] = {o->pop_given, o->gens_given, o->seed_given, o->threads_given};
    tn_atomic_file f;
    int i;
    if (strchr(o->scenario, '\n') || (o->ranges && strchr(o->ranges, '\n')) ||
        (o->ga_file && strchr(o->ga_file, '\n'))) {
        tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "an argument holds a newline");
        return -1;
    }
    tnt_join(path, sizeof path, dir, "run.args");
    if (tn_atomic_open(&f, path, err) != TN_OK)
        return -1;
    fprintf(f.fp, "%s\n", absolute(o->scenario, abs, sizeof abs));
    if (o->ranges)
        fprintf(f.fp, "--ranges\n%s\n", absolute(o->ranges, abs, sizeof abs));
    if (o->ga_file)
        fprintf(f.fp, "--ga\n%s\n", absolute(o->ga_file, abs, sizeof abs));
    for (i = 0; i < 4; i++)
        if (given[i])
            fprintf(f.fp, "%s\n%ld\n", names[i], vals[i]);
    return tn_atomic_commit(&f, err) == TN_OK ? 0 : -1;
}

/* reads DIR/run.args into an argument vector, "run.args" first and then one line each (in
 * *buf, freed by the caller); returns the count, 0 when the file is absent, -1 on error
 * (printed) */
static int read_args(const char *dir, char **buf, char **argv, int max)
{
    char path[1024];
    FILE *f;
    long n = 0;
    int argc = 1, e;
    char *p;
    *buf = NULL;
    tnt_join(path, sizeof path, dir, "run.args");
    if (!(f = fopen(path, "rb"))) {
        if (errno == ENOENT)
            return 0;
        return tnt_failf(PROG, path, "cannot read the run's options: %s", strerror(errno)), -1;
    }
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || n > 65536 || fseek(f, 0, SEEK_SET) ||
        !(*buf = malloc((size_t)n + 1)) || fread(*buf, 1, (size_t)n, f) != (size_t)n) {
        e = errno;
        fclose(f);
        return tnt_failf(PROG, path, "cannot read the run's options: %s",
                         n > 65536 ? "larger than 64 KiB" : strerror(e)), -1;
    }
    fclose(f);
    (*buf)[n] = '\0';
    argv[0] = "run.args";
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

/* ---- a generation's work: fitness.csv row, initial best, checkpoint, progress ---- */

int tnt_evolve_generation(tnt_evolve_run *r, const tn_ga_progress *g)
{
    if (g->generation == 0) {
        double genes[2 * TN_MAX_DOFS];
        double fit = tn_ga_best(r->ga, genes);
        if (tnt_evolve_write_genome(r->paths.init_genes, r->sc, &r->params, genes, fit,
                                    &r->err) != 0 ||
            tnt_evolve_write_keyframe(r->paths.init_yaml, r->sc, genes, fit,
                                      "best of generation 0", &r->params, &r->err) != 0)
            return r->failed = 1;
    }
    /* the row first, then the checkpoint: a checkpoint at generation g always has the rows
     * 0 .. g before it, and a resume drops any row past g */
    fprintf(r->csv, "%d,%.17g,%.17g,%.17g,%.17g,%ld,%.3f\n", g->generation, g->best, g->mean,
            g->worst, g->std, g->evaluations, g->seconds);
    if (fflush(r->csv) != 0 || ferror(r->csv)) {
        tn_error_set(&r->err, TN_ERR_IO, r->paths.csv, 0, 0, "cannot append a row: %s",
                     strerror(errno));
        r->failed = 1;
    } else if (tn_ga_save(r->ga, r->paths.checkpoint, &r->err) != TN_OK) {
        r->failed = 1;
    } else {
        tnt_progress_update(&r->progress, g);
    }
    return r->failed;
}

/* the command's callback: over MPI the leader writes, and every rank stops where any one
 * must */
static int on_generation(const tn_ga_progress *g, void *user)
{
    tnt_evolve_run *r = user;
    tnt_mpi_unit("generation");
    if (!tnt_mpi_leader())
        return tnt_mpi_any(tnt_evolve_stop);
    tnt_evolve_generation(r, g);
    return tnt_mpi_size() > 1 ? tnt_mpi_any(r->failed || tnt_evolve_stop) : r->failed;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

#define MAX_ARGS 64

/* The options of the run: the command line, and on --resume DIR the options the run was
 * started with (DIR/run.args) under those given now. *args_buf keeps the stored strings.
 * Returns -1 to go on, else the exit status (0 after --help). */
static int gather_options(int argc, char **argv, options *o, char **args_buf)
{
    char *stored[MAX_ARGS];
    int rc, nstored;
    memset(o, 0, sizeof *o);
    *args_buf = NULL;
    if ((rc = parse_options(argc, argv, o)) != 0)
        return rc == 1 ? 0 : rc;
    if (o->resume && o->dir) {
        const char *dir = o->dir;
        nstored = read_args(dir, args_buf, stored, MAX_ARGS);
        if (nstored < 0)
            return 1;
        if (nstored > 0) {
            memset(o, 0, sizeof *o);
            if ((rc = parse_options(nstored, stored, o)) != 0 ||
                (rc = parse_options(argc, argv, o)) != 0)
                return rc == 1 ? 0 : rc;
            o->dir = dir;
        }
    }
    if (!o->dir)
        return tnt_opts_error(PROG, "needs an output folder: -o DIR (or --resume DIR)");
    if (!o->scenario)
        return tnt_opts_error(PROG, "%s", o->resume ? "the folder holds no run.args: give the "
                              "SCENARIO and options of the run" : "needs a SCENARIO file");
    return -1;
}

int tnt_evolve_prepare(tnt_evolve_run *r, int argc, char **argv)
{
    options *o = &r->o;
    tn_error err;
    int rc;
    memset(r, 0, sizeof *r);
    if ((rc = gather_options(argc, argv, o, &r->args_buf)) >= 0 ||
        (rc = resolve_params(o, &r->params)) != 0)
        return rc;
    r->threads = tnt_workers(r->params.threads, r->params.population); /* never idle ones */
    tnt_evolve_paths_init(&r->paths, o->dir);
    tn_error_clear(&err);
    /* never start over a run's folder: its checkpoint and results are good data */
    if (!o->resume && (exists(r->paths.checkpoint) || exists(r->paths.csv))) {
        tnt_failf(PROG, o->dir, "the folder already holds a run (%s); continue it with --resume "
                  "or choose another folder", exists(r->paths.checkpoint) ? "checkpoint.ga" :
                  "fitness.csv");
        return 2;
    }
    if (tn_scenario_new(&r->sc, &err) != TN_OK ||
        tn_scenario_load(r->sc, o->scenario, o->ranges, &err) != TN_OK ||
        tn_scenario_prepare(r->sc, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    return -1;
}

int tnt_evolve_new_ga(tnt_evolve_run *r, const tn_ga_problem *pb)
{
    tn_error err;
    tn_error_clear(&err);
    if (tnt_mpi_leader())
        tnt_body_note(r->sc);
    if (tn_ga_new(&r->ga, pb, &r->params, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    return 0;
}

int tnt_evolve_check(tnt_evolve_run *r)
{
    tn_error err;
    tn_error_clear(&err);
    r->resumed = 0;
    if (!r->o.resume || !exists(r->paths.checkpoint))
        return 0;
    /* the checkpoint must load before anything in the folder is touched */
    if (tn_ga_load(r->ga, r->paths.checkpoint, &err) != TN_OK) {
        tnt_fail(PROG, &err);
        if (strstr(err.message, "another problem"))
            fprintf(stderr, "%s: note: the run in %s was made with another scenario or "
                            "range table (its options are in run.args)\n", PROG, r->o.dir);
        fprintf(stderr, "%s: note: nothing in %s was changed\n", PROG, r->o.dir);
        return -1;
    }
    r->resumed = 1;
    if (tnt_evolve_check_genome(r->paths.init_genes, r->sc, &r->params, NULL, NULL,
                                &err) != 0) {
        tnt_fail(PROG, &err);
        fprintf(stderr, "%s: note: nothing in %s was changed\n", PROG, r->o.dir);
        return -1;
    }
    return 0;
}

int tnt_evolve_open(tnt_evolve_run *r, FILE *progress)
{
    const options *o = &r->o;
    tn_error err;
    tn_error_clear(&err);
    if (!tnt_mpi_leader())
        return 0; /* the others only needed the checkpoint */
    if (r->resumed) {
        if (tnt_evolve_rebuild_csv(r->paths.csv, tn_ga_generation(r->ga), &err) != 0)
            return tnt_fail(PROG, &err), -1;
    } else {
        if (tnt_make_dir(o->dir, &err) != 0 || tnt_evolve_new_csv(r->paths.csv, &err) != 0)
            return tnt_fail(PROG, &err), -1;
        if (o->resume)
            fprintf(stderr, "%s: note: %s has no checkpoint yet; starting from generation 0\n",
                    PROG, o->dir);
    }
    if (!r->resumed && write_args(o->dir, o, &err) != 0)
        return tnt_fail(PROG, &err), -1;
    if (!(r->csv = fopen(r->paths.csv, "a")))
        return tnt_failf(PROG, r->paths.csv, "cannot append: %s", strerror(errno)), -1;
    if (r->resumed)
        fprintf(stderr, "evolve: resuming %s at generation %d of %d\n", o->dir,
                tn_ga_generation(r->ga), r->params.generations);
    if (tnt_mpi_size() > 1)
        fprintf(stderr, "evolve: %d MPI ranks share every generation (%s)\n", tnt_mpi_size(),
                tnt_mpi_name());
    tnt_progress_init(&r->progress, progress, "damage");
    return 0;
}

int tnt_evolve_end(tnt_evolve_run *r, int rc, const tn_error *err)
{
    int status;
    tnt_progress_finish(&r->progress);
    if (r->csv)
        fclose(r->csv);
    r->csv = NULL;
    if (r->failed)
        return tnt_fail(PROG, &r->err);
    if (rc == TN_GA_STOPPED && !tnt_mpi_leader())
        return tnt_evolve_stop_status();
    if (rc == TN_GA_STOPPED) {
        fprintf(stderr, "evolve: stopped by signal %d after generation %d of %d; the checkpoint "
                        "is saved: 'tentou evolve --resume %s' continues\n", (int)stop_signal,
                tn_ga_generation(r->ga), r->params.generations, r->o.dir);
        return tnt_evolve_stop_status();
    }
    if (rc != TN_OK)
        return tnt_fail(PROG, err);
    status = 0;
    if (tnt_mpi_leader())
        status = tnt_evolve_finish(&r->paths, r->sc, r->o.scenario, r->o.ranges, r->ga,
                                   &r->params, r->threads) ? 1 : 0;
    return status;
}

void tnt_evolve_free(tnt_evolve_run *r)
{
    if (r->csv)
        fclose(r->csv);
    tn_ga_free(r->ga);
    tn_scenario_free(r->sc);
    free(r->args_buf);
    memset(r, 0, sizeof *r);
}

int tnt_cmd_evolve(int argc, char **argv)
{
    tn_ga_problem problem;
    tn_fitness *fit = NULL;
    tn_ga_run_opts ropts;
    tnt_evolve_run r;
    tn_error err;
    int rc;

    if ((rc = tnt_evolve_prepare(&r, argc, argv)) >= 0)
        goto out;
    rc = 1;
    tn_error_clear(&err);
    if (tn_fitness_new(&fit, r.sc, r.threads, &err) != TN_OK) {
        tnt_fail(PROG, &err);
    } else {
        tn_fitness_problem(fit, NULL, &problem); /* the checkpoint checks the parameters */
        tnt_mpi_share(&problem);
        tnt_evolve_new_ga(&r, &problem);
    }
    /* over MPI: every rank has read its inputs before the leader writes anything */
    if (!tnt_mpi_all(r.ga != NULL) || !tnt_mpi_all(tnt_evolve_check(&r) == 0) ||
        !tnt_mpi_all(tnt_evolve_open(&r, stderr) == 0))
        goto out;
    fprintf(stderr, "evolve: %d worker%s, each evaluating %s\n", r.threads,
            r.threads > 1 ? "s" : "", tn_fitness_path(fit));
    tnt_mpi_begin();
    tnt_evolve_signals(1);
    memset(&ropts, 0, sizeof ropts);
    ropts.stop = tnt_mpi_size() > 1 ? NULL : &tnt_evolve_stop; /* over MPI the callback agrees */
    ropts.callback = on_generation;
    ropts.callback_user = &r;
    rc = tn_ga_run(r.ga, &ropts, &err);
    tnt_evolve_signals(0);
    rc = tnt_evolve_end(&r, rc, &err);
out:
    tnt_evolve_free(&r);
    tn_fitness_free(fit);
    return rc;
}
