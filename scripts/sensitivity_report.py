#!/usr/bin/env python3
"""The sensitivity report (scripts/sensitivity.sh): for the paper's push and each variant, the
groups' start and end differences with their intervals and tests, whether the curves have
flattened, and a verdict on the paper's conclusion (ii) -- the elderly and the adults start at
about the same damage and end far apart. Reads OUT/VARIANT/data (written by paper_report.py),
writes OUT/sensitivity.md. Standard library only."""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stats  # noqa: E402  (scripts/stats.py)

def describe(variant):
    """The variant's one-line description, from the first line of its scenario file."""
    if variant == "baseline":
        return "the paper's push as reproduced (models/scenarios/paper-push.yaml)"
    if variant == "init-stance":
        return ("the initial population near the stance, not uniform in the ranges "
                "(models/ga/near-stance.yaml: init_spread 0.1)")
    if variant == "stance-shared":
        return ("one stance for both groups: the adults start from the elderly stance "
                "(models/ranges/adult-30-50-elderly-stance.yaml)")
    path = os.path.join("models", "scenarios", "sensitivity", variant + ".yaml")
    try:
        with open(path) as f:
            line = f.readline()
    except OSError:
        return variant
    return line.split(": ", 1)[-1].strip().rstrip(".") if ": " in line else variant


def read_runs(folder):
    """{group: {"init": [...], "final": [...]}} in the order of data/runs.csv (elderly first)."""
    runs = {}
    with open(os.path.join(folder, "data", "runs.csv")) as f:
        for r in csv.DictReader(f):
            g = runs.setdefault(r["group"], {"init": [], "final": []})
            g["init"].append(float(r["initial_damage"]))
            g["final"].append(float(r["final_damage"]))
    return runs


def flattening(folder, group):
    """How much the mean best damage still fell over the last fifth of the generations, in
    percent of its fall since generation 0 (small: the curve has flattened)."""
    rows = []
    with open(os.path.join(folder, "data", f"fig2-{group}.dat")) as f:
        for line in f:
            if not line.startswith("#"):
                rows.append(float(line.split()[1]))
    last = len(rows) - 1
    at = rows[int(round(0.8 * last))]
    total = rows[0] - rows[last]
    return 100.0 * (at - rows[last]) / total if total > 0 else 0.0


def verdict(start, end):
    """Both halves of conclusion (ii): the groups start alike (no test tells them apart) and
    end apart with the elderly higher. Each half holds or fails on its own."""
    def apart(c):
        return c["welch_p"] < 0.05 and c["mw_p"] < 0.05
    first = ("start: fails (apart)" if apart(start) else
             f"start: holds (not told apart, power {start['power']:.2f})")
    if not apart(end):
        last = f"end: not shown (not told apart, power {end['power']:.2f})"
    else:
        last = "end: holds (elderly higher)" if end["diff"] > 0 else "end: flips (elderly lower)"
    whole = "**holds**" if first.startswith("start: holds") and last == "end: holds (elderly higher)" \
        else "**fails**" if first.startswith("start: fails") or "flips" in last else "**not shown**"
    return f"{whole}; {first}; {last}"


def best_at(run, generation):
    """The best damage of a run (its fitness.csv) at a generation, or None if it stopped earlier."""
    with open(os.path.join(run, "fitness.csv")) as f:
        for r in csv.DictReader(f):
            if int(r["generation"]) == generation:
                return float(r["best"])
    return None


def last_generation(folder):
    """The generation a paper.sh folder's runs ended at (the first run's last fitness row)."""
    runs = os.path.join(folder, "runs")
    group = sorted(os.listdir(runs))[0]
    seed = sorted(d for d in os.listdir(os.path.join(runs, group))
                  if os.path.isdir(os.path.join(runs, group, d)))[0]
    with open(os.path.join(runs, group, seed, "fitness.csv")) as f:
        return max(int(r["generation"]) for r in csv.DictReader(f))


def longer_run(full, generations):
    """Lines comparing the groups of a longer run of the baseline (a paper.sh folder) at this
    study's generation count and at the longer run's end: if the verdict and the difference
    agree, the study's shorter evolutions decide what the full ones would."""
    groups = sorted(os.listdir(os.path.join(full, "runs")),
                    key=lambda g: (not g.startswith("elderly"), g))
    groups = [g for g in groups if os.path.isdir(os.path.join(full, "runs", g))]
    if len(groups) != 2:
        return []
    at, end, last = {}, {}, {}
    for g in groups:
        base = os.path.join(full, "runs", g)
        seeds = sorted(d for d in os.listdir(base) if os.path.isdir(os.path.join(base, d)))
        at[g], end[g] = [], []
        for d in seeds:
            rows = os.path.join(base, d, "fitness.csv")
            if not os.path.isfile(rows):
                continue
            with open(rows) as f:
                gens = [int(r["generation"]) for r in csv.DictReader(f)]
            last[g] = gens[-1]
            x = best_at(os.path.join(base, d), generations)
            if x is not None:
                at[g].append(x)
                end[g].append(best_at(os.path.join(base, d), gens[-1]))
    if any(len(at[g]) < 2 for g in groups) or last[groups[0]] <= generations:
        return []
    L = ["\n## Are %d generations enough?\n" % generations,
         "The baseline's longer run (%s: %d and %d seeds, %d generations) tested at generation "
         "%d and at its end, as the table tests each variant:\n"
         % (os.path.basename(os.path.normpath(full)), len(at[groups[0]]), len(at[groups[1]]),
            last[groups[0]], generations),
         "| generation | elderly best | adult best | elderly − adult [95 % CI] | "
         "p (Welch / MW) |", "|---|---|---|---|---|"]
    for label, xs in ((str(generations), at), (str(last[groups[0]]), end)):
        c = stats.compare(xs[groups[0]], xs[groups[1]])
        m0, s0 = stats.mean_sd(xs[groups[0]])
        m1, s1 = stats.mean_sd(xs[groups[1]])
        L.append(f"| {label} | {m0:.0f} ± {s0:.0f} | {m1:.0f} ± {s1:.0f} | "
                 f"{c['diff']:+.0f} [{c['diff_ci'][0]:+.0f}, {c['diff_ci'][1]:+.0f}] | "
                 f"{c['welch_p']:.2g} / {c['mw_p']:.2g} |")
    return L


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--full", help="a longer run of the baseline (a paper.sh folder) to show "
                    "whether this study's generation count is enough")
    a = ap.parse_args()
    variants = sorted(d for d in os.listdir(a.out)
                      if os.path.isfile(os.path.join(a.out, d, "data", "runs.csv")))
    if "baseline" in variants:
        variants.remove("baseline")
        variants.insert(0, "baseline")
    if not variants:
        sys.exit(f"sensitivity_report: no variant with data/runs.csv in {a.out}")
    L = []
    w = L.append
    w("# How the paper's second conclusion depends on what the paper leaves open\n")
    w("Conclusion (ii) of Zhao, Zhou and Cai: the elderly and the adults start at about the same "
      "damage and end far apart after the evolution. Each row below reruns the paper's "
      "experiment (both range tables, the same GA) with one assumption changed "
      "(models/scenarios/sensitivity/), and tests the groups at the start (generation 0's best) "
      "and at the end (the final best) with Welch's t and the Mann-Whitney U test; \"apart\" "
      "when both reject equality at 5 %. Intervals: 95 % bootstrap intervals of the difference "
      "elderly − adult (D in N). *Still falling*: how much the mean best damage fell over the "
      "last fifth of the generations, in percent of its whole fall (a few percent: flattened).\n")
    w("| variant | seeds | start: elderly − adult [95 % CI], p (Welch / MW) | "
      "end: elderly − adult [95 % CI], p (Welch / MW) | seeds needed (end) | "
      "still falling (elderly / adult) | conclusion (ii) |")
    w("|---|---|---|---|---|---|---|")
    for v in variants:
        folder = os.path.join(a.out, v)
        runs = read_runs(folder)
        groups = list(runs)
        if len(groups) != 2 or any(len(runs[g]["final"]) < 2 for g in groups):
            continue
        s = stats.compare(runs[groups[0]]["init"], runs[groups[1]]["init"])
        e = stats.compare(runs[groups[0]]["final"], runs[groups[1]]["final"])
        fl = [flattening(folder, g) for g in groups]
        w(f"| **{v}**: {describe(v)} ([Figure 2]({v}/fig2-damage.png)) | {s['n'][0]} | "
          f"{s['diff']:+.0f} [{s['diff_ci'][0]:+.0f}, {s['diff_ci'][1]:+.0f}], "
          f"{s['welch_p']:.2g} / {s['mw_p']:.2g} | "
          f"{e['diff']:+.0f} [{e['diff_ci'][0]:+.0f}, {e['diff_ci'][1]:+.0f}], "
          f"{e['welch_p']:.2g} / {e['mw_p']:.2g} | {e['seeds_needed']} | "
          f"{fl[0]:.1f} % / {fl[1]:.1f} % | {verdict(s, e)} |")
    if a.full:
        gens = last_generation(os.path.join(a.out, variants[0]))
        L.extend(longer_run(a.full, gens))
    w("\nRerun one variant with `scripts/sensitivity.sh --only NAME` (its runs, Figure 2 and "
      "report land in out/sensitivity/NAME), the whole study with `make sensitivity`.")
    with open(os.path.join(a.out, "sensitivity.md"), "w") as f:
        f.write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
