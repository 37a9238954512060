/* The files of `tentou evolve` (see cmd_evolve.h). */
#include "cmd_evolve.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define GENOME_MAGIC "# tentou genome 1"
#define DEG (180.0 / 3.14159265358979323846) /* degrees per radian */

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
    char temp[1100];
    int j, n = tn_fitness_ngene(sc);
    FILE *f = tnt_atomic_open(path, temp, sizeof temp, err);
    if (!f)
        return -1;
    fprintf(f, "%s: fitness and genes as hex floats (exact)\n", GENOME_MAGIC);
    fprintf(f, "fingerprint %016" PRIx64 "\nngene %d\nfitness %a\n",
            tn_fitness_fingerprint(sc, params), n, fitness);
    for (j = 0; j < n; j++)
        fprintf(f, "%a\n", genes[j]);
    return tnt_atomic_close(f, temp, path, err);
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
    char temp[1100];
    FILE *f = tnt_atomic_open(path, temp, sizeof temp, err);
    if (!f)
        return -1;
    fprintf(f, "%s\n", TNT_EVOLVE_CSV_HEADER);
    return tnt_atomic_close(f, temp, path, err);
}

int tnt_evolve_rebuild_csv(const char *path, int generation, tn_error *err)
{
    char line[1024], temp[1100];
    FILE *in = fopen(path, "r"), *out;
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
    if (!(out = tnt_atomic_open(path, temp, sizeof temp, err))) {
        fclose(in);
        return -1;
    }
    fputs(line, out);
    while (want <= generation && fgets(line, sizeof line, in)) {
        char *end;
        long g = strtol(line, &end, 10);
        lineno++;
        if (end == line || *end != ',' || g != want || !strchr(line, '\n'))
            break;
        fputs(line, out);
        want++;
    }
    fclose(in);
    if (want <= generation) {
        fclose(out);
        remove(temp);
        tn_error_set(err, TN_ERR_PARSE, path, lineno, 1,
                     "expected the row of generation %d (the checkpoint is at generation %d); "
                     "the file cannot be rebuilt, nothing was changed", want, generation);
        return -1;
    }
    return tnt_atomic_close(out, temp, path, err);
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
    return tnt_write_fall(sc, &c, scenario, keyframe, dir, 1, s, d, &end);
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
    fprintf(f, "  final_pose:   # DOF angles at the end (degrees)\n");
    for (j = 0; j < m->ndof; j++)
        fprintf(f, "    %s: %.4f\n", m->dof_name[j], s->q[7 * m->floating + j] * DEG);
    fprintf(f, "  links:   # weight, peak vertical force (N), first impact (s), speed (m/s)\n");
    for (l = 0; l < m->nlink; l++) {
        fprintf(f, "    %s: {weight: %.9g, peak_force: %.9g, first_impact: ", m->link_name[l],
                m->link_damage_weight[l], d->link_peak_force[l]);
        put_time(f, d->link_first_impact[l]);
        fprintf(f, ", impact_speed: %.9g}\n", d->link_impact_speed[l]);
    }
}

int tnt_evolve_finish(const tnt_evolve_paths *p, const tn_scenario *sc, const char *scenario,
                      const char *ranges, const tn_ga *ga, const tn_ga_params *params)
{
    static double best[2 * TN_MAX_DOFS], init[2 * TN_MAX_DOFS];
    tn_state *s_init = NULL, *s_best = NULL;
    tn_damage *d = malloc(2 * sizeof *d);
    double best_fit, init_fit, reduction, secs;
    char temp[1100], ckpt_text[64];
    tn_error err;
    FILE *f;
    long evals;
    int rc = 1;

    tn_error_clear(&err);
    s_init = tn_state_new(&sc->model);
    s_best = tn_state_new(&sc->model);
    if (!d || !s_init || !s_best) {
        fprintf(stderr, "tentou evolve: out of memory\n");
        goto out;
    }
    best_fit = tn_ga_best(ga, best);
    if (tnt_evolve_check_genome(p->init_genes, sc, params, init, &init_fit, &err) != 0) {
        tnt_fail(&err);
        goto out;
    }
    if (tnt_evolve_write_keyframe(p->best_yaml, sc, best, best_fit, "evolved best", params,
                                  &err) != 0) {
        tnt_fail(&err);
        goto out;
    }
    if (write_fall(p, "initial-best", sc, scenario, init, "initial-best.yaml", s_init, &d[0]) ||
        write_fall(p, "best", sc, scenario, best, "best.yaml", s_best, &d[1]))
        goto out;
    /* the replay runs the same code on a fresh state: it must give the GA's number */
    if (d[0].damage != init_fit || d[1].damage != best_fit)
        fprintf(stderr, "tentou evolve: warning: replayed damage differs from the GA's "
                        "(initial %.17g vs %.17g, best %.17g vs %.17g)\n", d[0].damage,
                init_fit, d[1].damage, best_fit);
    reduction = init_fit > 0 ? 100.0 * (init_fit - best_fit) / init_fit : 0.0;
    evals = tn_ga_evaluations(ga);
    /* search time from the checkpoint (kept across resumes) */
    {
        FILE *c = fopen(p->checkpoint, "r");
        char line[256];
        secs = 0.0;
        while (c && fgets(line, sizeof line, c))
            if (sscanf(line, "seconds %63s", ckpt_text) == 1)
                secs = strtod(ckpt_text, NULL);
        if (c)
            fclose(c);
    }
    if (!(f = tnt_atomic_open(p->summary, temp, sizeof temp, &err))) {
        tnt_fail(&err);
        goto out;
    }
    fprintf(f, "# tentou evolve summary\nscenario: %s\nranges: %s\nbody: %s\n", scenario,
            ranges ? ranges : (sc->ranges_path[0] ? sc->ranges_path : "null"), sc->body_path);
    fprintf(f, "seed: %" PRIu64 "\npopulation: %d\ngenerations: %d\ngenes: %d\n", params->seed,
            params->population, params->generations, tn_ga_ngene(ga));
    fprintf(f, "ga: {tournament: %d, crossover: %s, sbx_eta: %.9g, blx_alpha: %.9g, "
               "crossover_prob: %.9g, mutation_eta: %.9g, mutation_prob: %.9g, elites: %d, "
               "init_spread: %.9g}\n",
            params->tournament, params->crossover == TN_GA_BLX ? "blx" : "sbx", params->sbx_eta,
            params->blx_alpha, params->crossover_prob, params->mutation_eta,
            params->mutation_prob < 0 ? 1.0 / tn_ga_ngene(ga) : params->mutation_prob,
            params->elites, params->init_spread);
    fprintf(f, "kp_range: [%.9g, %.9g]   # N m/rad, log scale\n", sc->reflex_kp_range[0],
            sc->reflex_kp_range[1]);
    fprintf(f, "threads: %d\nevaluations: %ld\nwall_time: %.3f   # s of search, resumes "
               "included\nevaluations_per_second: %.3f\n", tn_ga_threads(ga), evals, secs,
            secs > 0 ? (double)evals / secs : 0.0);
    fprintf(f, "initial_damage: %.17g   # best of generation 0\nfinal_damage: %.17g\n"
               "reduction_percent: %.6f\n", init_fit, best_fit, reduction);
    put_fall(f, "initial_best", sc, &d[0], s_init, init_fit, 0);
    put_fall(f, "final_best", sc, &d[1], s_best, best_fit, tn_ga_generation(ga));
    if (tnt_atomic_close(f, temp, p->summary, &err) != 0) {
        tnt_fail(&err);
        goto out;
    }
    printf("evolve: D %.1f (generation 0's best) -> %.1f after %d generations (%.1f%% lower), "
           "%ld evaluations, %.1f eval/s -> %s\n", init_fit, best_fit, tn_ga_generation(ga),
           reduction, evals, secs > 0 ? (double)evals / secs : 0.0, p->dir);
    rc = 0;
out:
    tn_state_free(s_init);
    tn_state_free(s_best);
    free(d);
    return rc;
}
