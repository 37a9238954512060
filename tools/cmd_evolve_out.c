/* The files of `tentou evolve` (see cmd_evolve.h). */
#include "cmd_evolve.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define GENOME_MAGIC "# tentou genome 1"

void tnt_evolve_paths_init(tnt_evolve_paths *p, const char *dir)
{
    snprintf(p->dir, sizeof p->dir, "%s", dir);
    tnt_join(p->checkpoint, sizeof p->checkpoint, p->dir, "checkpoint.ga");
    tnt_join(p->csv, sizeof p->csv, p->dir, "fitness.csv");
    tnt_join(p->init_genes, sizeof p->init_genes, p->dir, "initial-best.genome");
    tnt_join(p->init_yaml, sizeof p->init_yaml, p->dir, "initial-best.yaml");
    tnt_join(p->best_yaml, sizeof p->best_yaml, p->dir, "best.yaml");
    tnt_join(p->summary, sizeof p->summary, p->dir, "summary.yaml");
}

/* ---- the exact genome ---- */

int tnt_evolve_write_genome(const char *path, const tn_scenario *sc, const tn_ga_params *params,
                            const double *genes, double fitness, tn_error *err)
{
    tn_atomic_file f;
    int j, n = tn_fitness_ngene(sc);
    if (tn_atomic_open(&f, path, err) != TN_OK)
        return -1;
    fprintf(f.fp, "%s: fitness and genes as hex floats (exact)\n", GENOME_MAGIC);
    fprintf(f.fp, "fingerprint %016" PRIx64 "\nngene %d\nfitness %a\n",
            tn_fitness_fingerprint(sc, params), n, fitness);
    for (j = 0; j < n; j++)
        fprintf(f.fp, "%a\n", genes[j]);
    return tn_atomic_commit(&f, err) == TN_OK ? 0 : -1;
}

int tnt_evolve_check_genome(const char *path, const tn_scenario *sc, const tn_ga_params *params,
                            double *genes, double *fitness, tn_error *err)
{
    char line[256];
    uint64_t fp;
    double fit, g;
    int j, n, want = tn_fitness_ngene(sc);
    FILE *f = fopen(path, "r");
    if (!f) {
        tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read generation 0's best genome: %s",
                     strerror(errno));
        return -1;
    }
    if (!fgets(line, sizeof line, f) || strncmp(line, GENOME_MAGIC, strlen(GENOME_MAGIC)) ||
        fscanf(f, "fingerprint %" SCNx64 " ngene %d fitness %lf", &fp, &n, &fit) != 3) {
        fclose(f);
        tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "not a genome file (corrupt?)");
        return -1;
    }
    if (fp != tn_fitness_fingerprint(sc, params) || n != want) {
        fclose(f);
        tn_error_set(err, TN_ERR_SCHEMA, path, 0, 0,
                     "the genome belongs to another scenario, range table or GA parameters");
        return -1;
    }
    for (j = 0; j < n; j++) {
        if (fscanf(f, "%lf", &g) != 1 || !isfinite(g)) {
            fclose(f);
            tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "truncated or corrupt at gene %d", j);
            return -1;
        }
        if (genes)
            genes[j] = g;
    }
    fclose(f);
    if (fitness)
        *fitness = fit;
    return 0;
}

int tnt_evolve_write_keyframe(const char *path, const tn_scenario *sc, const double *genes,
                              double fitness, const char *what, const tn_ga_params *params,
                              tn_error *err)
{
    tn_control c;
    char comment[300];
    tn_fitness_control(sc, genes, &c);
    snprintf(comment, sizeof comment, "tentou evolve: %s, D = %.17g (seed %" PRIu64
             ", population %d)", what, fitness, params->seed, params->population);
    return tn_keyframe_write(&c, &sc->model, path, comment, err) == TN_OK ? 0 : -1;
}

/* ---- fitness.csv ---- */

int tnt_evolve_new_csv(const char *path, tn_error *err)
{
    tn_atomic_file f;
    if (tn_atomic_open(&f, path, err) != TN_OK)
        return -1;
    fprintf(f.fp, "%s\n", TNT_EVOLVE_CSV_HEADER);
    return tn_atomic_commit(&f, err) == TN_OK ? 0 : -1;
}

int tnt_evolve_rebuild_csv(const char *path, int generation, tn_error *err)
{
    char line[1024];
    FILE *in = fopen(path, "r");
    tn_atomic_file out;
    int want = 0, lineno = 1;
    if (!in) {
        tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read it to resume: %s",
                     strerror(errno));
        return -1;
    }
    if (!fgets(line, sizeof line, in) || strcmp(line, TNT_EVOLVE_CSV_HEADER "\n")) {
        fclose(in);
        tn_error_set(err, TN_ERR_PARSE, path, 1, 1, "not a fitness.csv of tentou evolve");
        return -1;
    }
    if (tn_atomic_open(&out, path, err) != TN_OK) {
        fclose(in);
        return -1;
    }
    fputs(line, out.fp);
    while (want <= generation && fgets(line, sizeof line, in)) {
        char *end;
        long g = strtol(line, &end, 10);
        lineno++;
        if (end == line || *end != ',' || g != want || !strchr(line, '\n'))
            break;
        fputs(line, out.fp);
        want++;
    }
    fclose(in);
    if (want <= generation) {
        tn_atomic_abort(&out);
        tn_error_set(err, TN_ERR_PARSE, path, lineno, 1,
                     "expected the row of generation %d (the checkpoint is at generation %d); "
                     "the file cannot be rebuilt, nothing was changed", want, generation);
        return -1;
    }
    return tn_atomic_commit(&out, err) == TN_OK ? 0 : -1;
}

/* ---- the falls of the initial and final best ---- */

/* runs a genome's fall into sub/ of the run folder: trajectory.csv, report.yaml,
 * trajectory.bvh; *d gets its damage */
static int write_fall(const tnt_evolve_paths *p, const char *sub, const tn_scenario *sc,
                      const char *scenario, const double *genes, const char *keyframe,
                      tn_state *s, tn_damage *d)
{
    char dir[1000];
    tn_control c;
    tn_episode_end end;
    snprintf(dir, sizeof dir, "%s/%s", p->dir, sub);
    tn_fitness_control(sc, genes, &c);
    return tnt_write_fall(PROG, sc, &c, scenario, keyframe, dir, 1, s, d, &end);
}

static void put_time(FILE *f, double t)
{
    if (t < 0)
        fprintf(f, "null");
    else
        fprintf(f, "%.9g", t);
}

static void put_fall(FILE *f, const char *name, const tn_scenario *sc, const tn_damage *d,
                     const tn_state *s, double fitness, int generation)
{
    const tn_model *m = &sc->model;
    int l, j;
    fprintf(f, "%s:\n  generation: %d   # the best up to this generation\n", name, generation);
    fprintf(f, "  damage: %.17g\n  fitness: %.17g        # as evaluated by the GA\n", d->damage,
            fitness);
    fprintf(f, "  hic15: %.9g\n  head_peak_acceleration: %.9g   # m/s^2\n", d->hic15,
            d->head_peak_accel);
    if (sc->head_link >= 0)
        fprintf(f, "  head_impact_speed: %.9g   # m/s, downward, at the head's first touch\n",
                d->link_impact_speed[sc->head_link]);
    fprintf(f, "  end_time: %.9g   # s\n", d->time);
    fprintf(f, "  final_root: [%.6g, %.6g, %.6g]   # pelvis position at the end (m)\n", s->q[0],
            s->q[1], s->q[2]);
    fprintf(f, "  final_pose:   # DOF angles at the end (degrees; m for a prismatic DOF)\n");
    for (j = 0; j < m->ndof; j++)
        fprintf(f, "    %s: %.4f\n", m->dof_name[j],
                s->q[7 * m->floating + j] / tn_model_dof_unit(m, j));
    fprintf(f, "  links:   # weight, peak vertical force (N), first impact (s), speed (m/s)\n");
    for (l = 0; l < m->nlink; l++) {
        fprintf(f, "    %s: {weight: %.9g, peak_force: %.9g, first_impact: ", m->link_name[l],
                m->link_damage_weight[l], d->link_peak_force[l]);
        put_time(f, d->link_first_impact[l]);
        fprintf(f, ", impact_speed: %.9g}\n", d->link_impact_speed[l]);
    }
}

/* search time from the checkpoint (kept across resumes) */
static double search_seconds(const char *checkpoint)
{
    FILE *c = fopen(checkpoint, "r");
    char line[256], text[64];
    double secs = 0.0;
    while (c && fgets(line, sizeof line, c))
        if (sscanf(line, "seconds %63s", text) == 1)
            secs = strtod(text, NULL);
    if (c)
        fclose(c);
    return secs;
}

/* summary.yaml: the run's settings, its speed and both falls */
static int write_summary(const tnt_evolve_paths *p, const tn_scenario *sc, const char *scenario,
                         const char *ranges, const tn_ga *ga, const tn_ga_params *params,
                         int threads, const double fit[2], const tn_damage d[2],
                         tn_state *const s[2], tn_error *err)
{
    double secs = search_seconds(p->checkpoint), reduction;
    long evals = tn_ga_evaluations(ga);
    char body[1100], ranges_clean[1100];
    tn_atomic_file f;
    if (tn_atomic_open(&f, p->summary, err) != TN_OK)
        return -1;
    tnt_clean_path(sc->body_path, body, sizeof body);
    tnt_clean_path(ranges ? ranges : sc->ranges_path, ranges_clean, sizeof ranges_clean);
    reduction = fit[0] > 0 ? 100.0 * (fit[0] - fit[1]) / fit[0] : 0.0;
    fprintf(f.fp, "# tentou evolve summary\nscenario: %s\nranges: %s\nbody: %s\n", scenario,
            ranges_clean[0] ? ranges_clean : "null", body);
    fprintf(f.fp, "seed: %" PRIu64 "\npopulation: %d\ngenerations: %d\ngenes: %d\n",
            params->seed, params->population, params->generations, tn_ga_ngene(ga));
    fprintf(f.fp, "ga: {tournament: %d, crossover: %s, sbx_eta: %.9g, blx_alpha: %.9g, "
                  "crossover_prob: %.9g, mutation_eta: %.9g, mutation_prob: %.9g, elites: %d, "
                  "init_spread: %.9g}\n",
            params->tournament, params->crossover == TN_GA_BLX ? "blx" : "sbx", params->sbx_eta,
            params->blx_alpha, params->crossover_prob, params->mutation_eta,
            params->mutation_prob < 0 ? 1.0 / tn_ga_ngene(ga) : params->mutation_prob,
            params->elites, params->init_spread);
    fprintf(f.fp, "kp_range: [%.9g, %.9g]   # N m/rad, log scale\n", sc->reflex_kp_range[0],
            sc->reflex_kp_range[1]);
    fprintf(f.fp, "threads: %d\nevaluations: %ld\nwall_time: %.3f   # s of search, resumes "
                  "included\nevaluations_per_second: %.3f\n", threads, evals, secs,
            secs > 0 ? (double)evals / secs : 0.0);
    fprintf(f.fp, "initial_damage: %.17g   # best of generation 0\nfinal_damage: %.17g\n"
                  "reduction_percent: %.6f\n", fit[0], fit[1], reduction);
    put_fall(f.fp, "initial_best", sc, &d[0], s[0], fit[0], 0);
    put_fall(f.fp, "final_best", sc, &d[1], s[1], fit[1], tn_ga_generation(ga));
    if (tn_atomic_commit(&f, err) != TN_OK)
        return -1;
    printf("evolve: D %.1f (generation 0's best) -> %.1f after %d generations (%.1f%% lower), "
           "%ld evaluations, %.1f eval/s -> %s\n", fit[0], fit[1], tn_ga_generation(ga),
           reduction, evals, secs > 0 ? (double)evals / secs : 0.0, p->dir);
    return 0;
}

int tnt_evolve_finish(const tnt_evolve_paths *p, const tn_scenario *sc, const char *scenario,
                      const char *ranges, const tn_ga *ga, const tn_ga_params *params,
                      int threads)
{
    static double best[2 * TN_MAX_DOFS], init[2 * TN_MAX_DOFS];
    tn_state *s[2];
    tn_damage *d = malloc(2 * sizeof *d);
    double fit[2];
    tn_error err;
    int rc = 1;

    tn_error_clear(&err);
    s[0] = tn_state_new(&sc->model);
    s[1] = tn_state_new(&sc->model);
    if (!d || !s[0] || !s[1]) {
        tnt_failf(PROG, NULL, "out of memory");
        goto out;
    }
    fit[1] = tn_ga_best(ga, best);
    if (tnt_evolve_check_genome(p->init_genes, sc, params, init, &fit[0], &err) != 0 ||
        tnt_evolve_write_keyframe(p->best_yaml, sc, best, fit[1], "evolved best", params,
                                  &err) != 0) {
        tnt_fail(PROG, &err);
        goto out;
    }
    if (write_fall(p, "initial-best", sc, scenario, init, "initial-best.yaml", s[0], &d[0]) ||
        write_fall(p, "best", sc, scenario, best, "best.yaml", s[1], &d[1]))
        goto out;
    /* the replay runs the same code on a fresh state: it must give the GA's number */
    if (d[0].damage != fit[0] || d[1].damage != fit[1])
        fprintf(stderr, "%s: warning: replayed damage differs from the GA's (initial %.17g vs "
                        "%.17g, best %.17g vs %.17g)\n", PROG, d[0].damage, fit[0], d[1].damage,
                fit[1]);
    if (write_summary(p, sc, scenario, ranges, ga, params, threads, fit, d, s, &err) != 0) {
        tnt_fail(PROG, &err);
        goto out;
    }
    rc = 0;
out:
    tn_state_free(s[0]);
    tn_state_free(s[1]);
    free(d);
    return rc;
}
