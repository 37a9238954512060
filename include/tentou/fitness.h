/* tentou: the falling fitness -- what the paper's GA minimises.
 *
 * A genome sets the reflex of one fall: for each of the model's DOFs a stiffness kp and a
 * target angle. Layout (ngene = 2 * ndof): genes[j] is DOF j's kp (N m/rad), searched on a log
 * scale within the scenario's reflex_kp_range; genes[ndof + j] is DOF j's target (rad), within
 * that DOF's movable range (model.dof_range). Everything else of the control comes from the
 * scenario (standing gains, onset, reflex damping kv); target rates are 0. The fitness is the
 * damage D of one episode from the scenario's settled start (lower is better).
 *
 * An evaluator owns one state, one damage record and one control per worker (and a lane state
 * for evaluating several genomes side by side), allocated once by tn_fitness_new; the scenario
 * is only read and must outlive the evaluator. tn_fitness_eval has the tn_ga_fitness
 * signature, so the GA calls it directly from its workers.
 *
 * GA parameters can be read from a small YAML file (tn_ga_params_load; docs/evolve.md). */
#ifndef TENTOU_FITNESS_H
#define TENTOU_FITNESS_H

#include <stdint.h>

#include "ga.h"
#include "scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tn_fitness tn_fitness; /* per-worker scratch over a shared scenario; opaque */

/* Genes of a scenario's genome: 2 * ndof. */
TN_API int tn_fitness_ngene(const tn_scenario *sc);
/* Bounds and log flags of every gene into lo, hi, log_scale (each ngene long). Fails when the
 * scenario's kp range is not 0 < min <= max or a DOF's range is reversed. */
TN_API tn_status tn_fitness_bounds(const tn_scenario *sc, double *lo, double *hi,
                                   unsigned char *log_scale, tn_error *err);
/* The control of a genome: the scenario's control with kp and target replaced (genes in real
 * units, as the GA passes them) and target_vel 0. */
TN_API void tn_fitness_control(const tn_scenario *sc, const double *genes, tn_control *c);
/* The genome of a control (the inverse of tn_fitness_control; clamps nothing). */
TN_API void tn_fitness_genes(const tn_scenario *sc, const tn_control *c, double *genes);

/* Creates an evaluator for sc with `workers` (>= 1) independent scratch sets; *out is owned by
 * the caller (tn_fitness_free). sc is borrowed and must not change while it is in use. */
TN_API tn_status tn_fitness_new(tn_fitness **out, const tn_scenario *sc, int workers,
                                tn_error *err);
TN_API void tn_fitness_free(tn_fitness *f); /* frees f; f may be NULL */
/* The fitness of a genome (tn_ga_fitness): D of one episode run with worker's scratch; +inf
 * when the simulation blew up or worker/ngene are wrong. user is the tn_fitness. */
TN_API double tn_fitness_eval(const double *genes, int ngene, void *user, int worker);
/* The fitness of n genomes (genes: n x ngene, row by row) into out (n), on worker's scratch:
 * side by side in SIMD lanes where the processor and the scenario allow it (see
 * tn_fitness_lanes), else one by one. Each out[i] is bit-identical to tn_fitness_eval's. */
TN_API void tn_fitness_eval_many(tn_fitness *f, const double *genes, int n, double *out,
                                 int worker);
/* How many episodes f runs side by side: the lane width (8 with AVX-512, 4 with AVX2, chosen
 * from the processor), or 1 without lanes. */
TN_API int tn_fitness_lanes(const tn_fitness *f);
/* The same in words, for a program to say which path runs: "8 lanes (AVX-512)", with ", a
 * batch's last 4 episodes in 4 lanes (AVX2)" when it hands them over (tn_fitness_narrow_tail),
 * "4 lanes (AVX2)" or "one by one". */
TN_API const char *tn_fitness_path(const tn_fitness *f);
/* Runs at most `most` episodes side by side from now on (1: one by one; the widest the
 * processor has otherwise, not above most): to compare the paths. Results do not change. */
TN_API tn_status tn_fitness_use_lanes(tn_fitness *f, int most, tn_error *err);
/* On (the default): 8 lanes hand a batch's (a GA generation's) last 4 or fewer episodes to 4
 * lanes where the processor has AVX2, whose step costs about 0.6 of the 8 lanes', instead of
 * stepping the idle lanes along. Off: every episode to its end in the 8. Results do not
 * change: this is to compare the paths. */
TN_API void tn_fitness_narrow_tail(tn_fitness *f, int on);
/* Episodes the 4 lanes have finished for the 8 so far (every worker; 0 without a hand-over). */
TN_API long tn_fitness_narrowed(const tn_fitness *f);
/* Runs the genome's episode once more on caller-owned s and d (either from the worker-free
 * path, for writing out a best fall), with frames through frame (may be NULL). */
TN_API tn_status tn_fitness_episode(const tn_scenario *sc, const double *genes, tn_state *s,
                                    tn_damage *d, tn_frame_fn frame, void *user,
                                    tn_episode_end *end);
/* Fills a GA problem for f: ngene, bounds (owned by f), the initial centre (the scenario's own
 * reflex: its kp and the stance's angles), the fitness (and fitness_many when f has lanes) and
 * its user, and the fingerprint of tn_fitness_fingerprint for p. With p NULL
 * the fingerprint covers the scenario only and tn_ga_load's own parameter checks (which name
 * the parameter) cover the search. */
TN_API void tn_fitness_problem(const tn_fitness *f, const tn_ga_params *p, tn_ga_problem *pb);

/* A hash of everything that defines the fitness landscape -- the body's numbers (masses,
 * geometry, ranges, joint properties), the floor and step, the pushes, the control, the
 * settled start, the damage weights, the episode's length and rest rule -- and of the search
 * parameters of p (may be NULL) that a resumed run must share (all but generations and
 * threads). Paths are left out, so a run may be resumed from another working folder. */
TN_API uint64_t tn_fitness_fingerprint(const tn_scenario *sc, const tn_ga_params *p);

/* ---- several GAs on one set of lanes ----
 * The paper evolves each age group's reflex in a GA of its own. Run side by side, a GA per
 * core, the group whose falls end sooner finishes first and its core idles, and each
 * generation ends with lanes emptying while its last falls run. A shared evaluator serves
 * several GAs -- each run by tn_ga_run in a thread of the caller's, with threads 1 -- from
 * one set of workers: a lane whose fall ends takes the next genome of whichever GA has one
 * waiting (the GA with the fewest generations evaluated first), so every lane stays busy
 * until the last GA's last generation. The scenarios may differ only in their range tables
 * (an age group's movable ranges and stance) and so in their settled start; each lane
 * carries its own. Every fitness is bit-identical to tn_fitness_eval's for its scenario, so
 * each GA's results are those of the GA run alone. */
typedef struct tn_fitness_shared tn_fitness_shared; /* opaque */
#define TN_FITNESS_SHARED_MAX 16 /* GAs one evaluator serves */

/* Creates an evaluator for the n scenarios sc[0..n-1] (borrowed; they must outlive it) with
 * `workers` (>= 1) threads of its own, each running at most `most` falls side by side (8: the
 * widest the processor has; 1: one by one). Fails, naming the scenario, when one differs from
 * sc[0] in more than its range table. *out is owned by the caller. */
TN_API tn_status tn_fitness_shared_new(tn_fitness_shared **out, const tn_scenario *const *sc,
                                       int n, int workers, int most, tn_error *err);
/* Joins the workers and frees f (f may be NULL); no GA may be running on it. */
TN_API void tn_fitness_shared_free(tn_fitness_shared *f);
/* Fills the GA problem of scenario k as tn_fitness_problem does for it alone (bounds, initial
 * centre, fingerprint: a checkpoint of either resumes with the other), its evaluations going
 * to f's workers. The GA's own threads only wait: run it with threads 1. */
TN_API tn_status tn_fitness_shared_problem(tn_fitness_shared *f, int k, const tn_ga_params *p,
                                           tn_ga_problem *pb, tn_error *err);
/* What runs, in words: tn_fitness_path's words for the workers' lanes. */
TN_API const char *tn_fitness_shared_path(const tn_fitness_shared *f);

/* Reads GA parameters from a YAML file over *p (keys absent keep their value): population,
 * generations, tournament, crossover (sbx | blx), sbx_eta, blx_alpha, crossover_prob,
 * mutation_eta, mutation_prob, elites, seed, threads, init_spread. Unknown keys and bad values are errors
 * at their line. Does not run tn_ga_check. */
TN_API tn_status tn_ga_params_load(tn_ga_params *p, const char *path, tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
