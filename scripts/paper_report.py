#!/usr/bin/env python3
"""The numbers of the paper's experiment (scripts/paper.sh): reads OUT/runs/GROUP/seedN (each a
`tentou evolve` folder), writes the figure data into OUT/data and the report OUT/report.md.
Standard library only; the statistics are scripts/stats.py."""
import argparse
import csv
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stats  # noqa: E402  (scripts/stats.py)

LABEL = {"elderly-65-85": "elderly (65-85 y)", "adult-30-50": "adult (30-50 y)",
         "adult-30-50-elderly-stance": "adult (30-50 y), elderly stance"}
POSE_DOFS = ["waist_y", "neck_y", "r_shoulder_y", "r_elbow_y", "r_hip_y", "r_knee_y", "r_ankle_y"]


def parse_summary(path):
    """The summary.yaml of tentou evolve: top-level scalars, and for initial_best / final_best
    their scalars, final_pose (degrees) and links (inline mappings)."""
    top, section, sub = {}, None, None
    with open(path) as f:
        for raw in f:
            line = raw.split(" #")[0].rstrip()
            if not line or line.lstrip().startswith("#"):
                continue
            indent = len(line) - len(line.lstrip())
            key, _, val = line.strip().partition(":")
            val = val.strip()
            if indent == 0:
                if val:
                    top[key] = val
                    section = None
                else:
                    section = top.setdefault(key, {})
                    sub = None
            elif indent == 2 and section is not None:
                if val:
                    section[key] = val
                    sub = None
                else:
                    sub = section.setdefault(key, {})
            elif indent == 4 and sub is not None:
                if val.startswith("{"):
                    fields = {}
                    for item in val.strip("{}").split(","):
                        k, _, v = item.partition(":")
                        fields[k.strip()] = v.strip()
                    sub[key] = fields
                else:
                    sub[key] = val
    return top


def num(v):
    return None if v in (None, "null") else float(v)


def read_fitness(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["best"]) for r in rows]


def head_height(traj):
    """(time, head link origin z) of a trajectory.csv"""
    out = []
    with open(traj) as f:
        lines = [l for l in f if not l.startswith("#")]
    reader = csv.DictReader(lines)
    for r in reader:
        out.append((float(r["time"]), float(r["head_z"])))
    return out


mean_sd = stats.mean_sd


def fmt(m, s, digits=0):
    return f"{m:.{digits}f} ± {s:.{digits}f}"


def touched(fall):
    """links that reached the floor after the start, in order of first impact"""
    hits = []
    for name, f in fall["links"].items():
        t = num(f["first_impact"])
        if t is not None and t > 0:
            hits.append((t, name))
    return [n for _, n in sorted(hits)]


def read_ranges(path):
    """{dof: (min, max)} in degrees from a range table (models/ranges/*.yaml)."""
    out, dof = {}, None
    with open(path) as f:
        for raw in f:
            line = raw.split("#")[0].rstrip()
            if not line.strip():
                continue
            indent = len(line) - len(line.lstrip())
            key, _, val = line.strip().partition(":")
            if indent == 2 and not val.strip():
                dof = key
                out[dof] = [None, None]
            elif indent == 4 and dof and key in ("min", "max"):
                out[dof][0 if key == "min" else 1] = float(val)
    return {k: tuple(v) for k, v in out.items() if None not in v}


def read_keyframe(path):
    """{dof: (kp, target in degrees)} of a keyframe file (best.yaml)."""
    out = {}
    with open(path) as f:
        for raw in f:
            line = raw.split("#")[0].strip()
            if ": {" in line:
                dof, _, rest = line.partition(": {")
                fields = {k.strip(): v for k, v in (item.split(":") for item in rest.rstrip("}").split(","))}
                out[dof.strip()] = (float(fields["kp"]), float(fields["target"]))
    return out


def limit_contacts(traj, ranges):
    """{dof: (times the angle went past a limit, share of frames past one)} over a fall's
    trajectory.csv (angles in radians there, ranges in degrees)."""
    with open(traj) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    out = {}
    for dof, (lo, hi) in ranges.items():
        if not rows or dof not in rows[0]:
            continue
        past = [not (lo <= math.degrees(float(r[dof])) <= hi) for r in rows]
        entries = sum(1 for i, p in enumerate(past) if p and (i == 0 or not past[i - 1]))
        out[dof] = (entries, sum(past) / len(past))
    return out


def write_ranges_section(w, a, runs):
    """Conclusion (iii) in numbers: where in its range each DOF's evolved target lies and how
    stiff, how often the fall drives joints past their limits, and the order of impact."""
    w("## 4. Conclusion (iii) in numbers: the ranges shape the fall\n")
    w("Over all seeds of each group, the final best reflex: each DOF's target as a position in "
      "its range (0 = the range's minimum, 1 = its maximum; mean ± sd), its stiffness kp (median, "
      "N m/rad), and during the final best fall how many times the angle went past a limit "
      "(mean per fall) and the share of the fall spent past one.\n")
    table = {}
    for g in a.groups:
        ranges = read_ranges(os.path.join("models", "ranges", g + ".yaml"))
        pos, kps, hits, share = {}, {}, {}, {}
        for r in runs[g]:
            kf = read_keyframe(os.path.join(r["dir"], "best.yaml"))
            lc = limit_contacts(os.path.join(r["dir"], "best", "trajectory.csv"), ranges)
            for dof, (lo, hi) in ranges.items():
                if dof in kf and hi > lo:
                    pos.setdefault(dof, []).append((kf[dof][1] - lo) / (hi - lo))
                    kps.setdefault(dof, []).append(kf[dof][0])
                if dof in lc:
                    hits.setdefault(dof, []).append(lc[dof][0])
                    share.setdefault(dof, []).append(lc[dof][1])
        table[g] = (ranges, pos, kps, hits, share)
    dofs = [d for d in table[a.groups[0]][0] if d in table[a.groups[0]][1]]
    head = " | ".join(f"{LABEL.get(g, g)}: range (deg), target in range, kp, limit hits, "
                      "time past" for g in a.groups)
    w(f"| DOF | {head} |")
    w("|---|" + "---|" * len(a.groups))
    for dof in dofs:
        cells = []
        for g in a.groups:
            ranges, pos, kps, hits, share = table[g]
            lo, hi = ranges[dof]
            cells.append(f"{lo:.0f}..{hi:.0f}, {fmt(*mean_sd(pos[dof]), 2)}, "
                         f"{statistics.median(kps[dof]):.0f}, "
                         f"{statistics.fmean(hits.get(dof, [0])):.1f}, "
                         f"{100 * statistics.fmean(share.get(dof, [0])):.0f} %")
        w(f"| {dof} | " + " | ".join(cells) + " |")
    w("")
    for g in a.groups:
        ranges, pos, kps, hits, share = table[g]
        edge = sorted((d for d in pos if abs(statistics.fmean(pos[d]) - 0.5) > 0.4),
                      key=lambda d: -abs(statistics.fmean(pos[d]) - 0.5))
        busy = sorted(hits, key=lambda d: -statistics.fmean(hits[d]))[:3]
        orders = {}
        for r in runs[g]:
            order = tuple(touched(r["summary"]["final_best"])[:3])
            orders[order] = orders.get(order, 0) + 1
        common = max(orders.items(), key=lambda kv: kv[1])
        w(f"- {LABEL.get(g, g)}: targets within 10 % of a range's end: "
          f"{', '.join(edge) or 'none'}; most limit hits: "
          + ", ".join(f"{d} ({statistics.fmean(hits[d]):.1f})" for d in busy)
          + f"; the most common first three links to hit the floor: "
          f"{' → '.join(common[0]) or '(none)'} ({common[1]} of {len(runs[g])} seeds).")
    w("")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--mode", default="quick")
    ap.add_argument("--seeds", type=int, required=True)
    ap.add_argument("--gens", type=int, required=True)
    ap.add_argument("--pop", type=int, required=True)
    ap.add_argument("--groups", nargs="+", required=True)
    ap.add_argument("--scenario", default="models/scenarios/paper-push.yaml")
    ap.add_argument("--elapsed", type=float, default=0.0)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--launcher", choices=["processes", "mpi", "shared"], default="processes",
                    help="how the runs went: processes side by side, one MPI job, or at once "
                         "on the shared lanes of tentou batch --shared (--jobs: its workers)")
    a = ap.parse_args()
    data = os.path.join(a.out, "data")
    os.makedirs(data, exist_ok=True)

    runs = {}
    for g in a.groups:
        runs[g] = []
        for s in range(1, a.seeds + 1):
            d = os.path.join(a.out, "runs", g, f"seed{s}")
            summ = parse_summary(os.path.join(d, "summary.yaml"))
            best = read_fitness(os.path.join(d, "fitness.csv"))
            if len(best) != a.gens + 1:
                sys.exit(f"paper_report: {d}/fitness.csv has {len(best)} rows, expected {a.gens + 1}")
            runs[g].append({"seed": s, "dir": d, "summary": summ, "best": best,
                            "init": float(summ["initial_damage"]),
                            "final": float(summ["final_damage"]),
                            "red": float(summ["reduction_percent"]),
                            "evals": int(summ["evaluations"]),
                            "secs": float(summ["wall_time"])})

    # Figure 2 data: best damage per generation over seeds
    for g in a.groups:
        with open(os.path.join(data, f"fig2-{g}.dat"), "w") as f:
            f.write("# generation mean sd min max (best damage over seeds)\n")
            for k in range(a.gens + 1):
                xs = [r["best"][k] for r in runs[g]]
                m, s = mean_sd(xs)
                f.write(f"{k} {m:.6f} {s:.6f} {min(xs):.6f} {max(xs):.6f}\n")

    # the representative run of each group: the seed whose final damage is the median
    rep = {}
    for g in a.groups:
        order = sorted(runs[g], key=lambda r: r["final"])
        rep[g] = order[(len(order) - 1) // 2]
    falls = []
    figno = 4
    for g in a.groups:
        for which, sub in (("initial", "initial-best"), ("final", "best")):
            traj = os.path.join(rep[g]["dir"], sub, "trajectory.csv")
            with open(os.path.join(data, f"fig3-{g}-{which}.dat"), "w") as f:
                f.write("# time (s) head link origin height (m)\n")
                for t, z in head_height(traj):
                    f.write(f"{t:.4f} {z:.6f}\n")
            falls.append((f"fig{figno}-{g}-{which}", f"{g}-{which}", traj, g, which))
            figno += 1
    with open(os.path.join(data, "falls.txt"), "w") as f:
        for fig, name, traj, _, _ in falls:
            f.write(f"{fig} {name} {traj}\n")

    # per-run table
    with open(os.path.join(data, "runs.csv"), "w") as f:
        f.write("group,seed,initial_damage,final_damage,reduction_percent,initial_hic15,"
                "final_hic15,evaluations,seconds\n")
        for g in a.groups:
            for r in runs[g]:
                s = r["summary"]
                f.write(f"{g},{r['seed']},{r['init']:.3f},{r['final']:.3f},{r['red']:.3f},"
                        f"{num(s['initial_best']['hic15']):.3f},{num(s['final_best']['hic15']):.3f},"
                        f"{r['evals']},{r['secs']:.1f}\n")

    write_report(a, runs, rep, falls)


def write_report(a, runs, rep, falls):
    g_e, g_a = a.groups[0], a.groups[1]
    L = []
    w = L.append
    evals = sum(r["evals"] for g in a.groups for r in runs[g])
    secs = sum(r["secs"] for g in a.groups for r in runs[g])
    w("# The paper's experiment, reproduced\n")
    w("Zhao, Zhou, Cai, *Simulation of Human Falling Action Considering the Movable Ranges of "
      "Body Joints*: a standing body pushed on the chest from the front with 1000 N for 0.1 s "
      "falls backward; a GA evolves the reflex (stiffness kp and target angle of each of the 21 "
      "DOFs, 42 genes) that minimises the damage D = sum of w_i x peak vertical floor force of "
      "link i, for the elderly and the adult joint-range tables.\n")
    w("## What was run\n")
    kind = {"quick": "the **quick** run (the paper's full run is `make paper ARGS=--full`, or "
                     "`scripts/paper.sh --full`)",
            "full": "the **full** run (the paper's 500 generations)",
            "custom": "a custom run"}[a.mode]
    w(f"- This report is from {kind}: {a.seeds} seeds x {a.gens} generations, population "
      f"{a.pop}, per group; scenario `{a.scenario}`, range tables "
      f"`models/ranges/{g_e}.yaml` and `models/ranges/{g_a}.yaml`.")
    w(f"- {evals} fitness evaluations in {secs / 60:.1f} min of search summed over the runs "
      f"({evals / secs if secs else 0:.1f} evaluations/s per run, " +
      (f"the runs at once on {a.jobs} shared worker thread(s), `tentou batch --shared`)"
       if a.launcher == "shared" else f"{a.jobs} run(s) side by side"
       f"{' as the ranks of one MPI job' if a.launcher == 'mpi' else ''})") +
      (f"; this invocation took {a.elapsed / 60:.1f} min." if a.elapsed > 0 else "."))
    w("- GA: binary tournament, SBX crossover (eta 15, p 0.9), polynomial mutation (eta 20, "
      "p 1/42), one elite; kp searched on a log scale in [1, 1000] N m/rad, targets inside each "
      "DOF's movable range; kv is the scenario's constant damping.")
    w("- Per-run numbers: `data/runs.csv`; each run's folder (`runs/GROUP/seedN`) holds "
      "fitness.csv, summary.yaml, best.yaml and the two falls.\n")

    # (1) the GA lowers damage
    w("## 1. The GA lowers the damage\n")
    w("![Figure 2](fig2-damage.png)\n")
    w("*Figure 2: best damage D per generation, mean over seeds (line) and ±1 standard "
      "deviation (band).*\n")
    w("| group | D, generation 0's best | D, final best | reduction | range of reduction |")
    w("|---|---|---|---|---|")
    spread = {}
    for g in a.groups:
        i = [r["init"] for r in runs[g]]
        f = [r["final"] for r in runs[g]]
        red = [r["red"] for r in runs[g]]
        spread[g] = (mean_sd(i), mean_sd(f), mean_sd(red))
        w(f"| {LABEL.get(g, g)} | {fmt(*mean_sd(i))} | {fmt(*mean_sd(f))} | "
          f"{fmt(*mean_sd(red), 1)} % | {min(red):.1f} .. {max(red):.1f} % |")
    w("\n(mean ± standard deviation over the seeds; D in N, weighted)\n")
    reds = {g: spread[g][2][0] for g in a.groups}
    lowest = min(min(r["red"] for r in runs[g]) for g in a.groups)
    nlower = sum(1 for g in a.groups for r in runs[g] if r["red"] > 0)
    nruns = sum(len(runs[g]) for g in a.groups)
    w(f"The GA lowered the best damage by {reds[g_e]:.1f} % (elderly) and {reds[g_a]:.1f} % "
      f"(adult) on average from generation 0's best; it lowered it in {nlower} of {nruns} runs "
      f"(smallest reduction {lowest:.1f} %). The paper reports a substantial reduction; "
      + ("ours agrees." if min(reds.values()) > 20 else
         "ours is smaller" + (", which the short run explains in part: Figure 2 is still "
                              "falling at the last generation." if a.gens < 500 else ".")) + "\n")

    # (2) the groups start alike and end apart
    w("## 2. The groups start at about the same damage and end apart\n")
    (mi_e, si_e), (mf_e, sf_e), _ = spread[g_e]
    (mi_a, si_a), (mf_a, sf_a), _ = spread[g_a]
    ci = stats.compare([r["init"] for r in runs[g_e]], [r["init"] for r in runs[g_a]])
    cf = stats.compare([r["final"] for r in runs[g_e]], [r["final"] for r in runs[g_a]])
    w(f"Two tests of the two groups' {a.seeds} seeds each, at the 5 % level: Welch's t (unequal "
      "variances) and the Mann-Whitney U test (no normality assumed); \"apart\" when both "
      "reject equality. Intervals are 95 % percentile bootstrap intervals (10,000 resamples). "
      "*Power* is the chance that this many seeds tell apart a true difference of the size "
      "observed; *seeds needed* is how many per group give 80 % power (two-sample t).\n")
    w("| | elderly [95 % CI] | adult [95 % CI] | elderly − adult [95 % CI] | Welch t (df), p | "
      "Mann-Whitney U, p | power | seeds needed |")
    w("|---|---|---|---|---|---|---|---|")
    for label, c in (("generation 0's best", ci), ("final best", cf)):
        w(f"| {label} | {c['mean'][0]:.0f} [{c['ci'][0][0]:.0f}, {c['ci'][0][1]:.0f}] | "
          f"{c['mean'][1]:.0f} [{c['ci'][1][0]:.0f}, {c['ci'][1][1]:.0f}] | "
          f"{c['diff']:+.0f} [{c['diff_ci'][0]:+.0f}, {c['diff_ci'][1]:+.0f}] | "
          f"{c['welch_t']:+.2f} ({c['welch_df']:.1f}), {c['welch_p']:.2g} | "
          f"{c['mw_u']:.0f}, {c['mw_p']:.2g} | {c['power']:.2f} | {c['seeds_needed']} |")
    w("")

    def apart(c):
        return c["welch_p"] < 0.05 and c["mw_p"] < 0.05

    def verdict(c):
        if apart(c):
            return "apart (both tests reject equality at 5 %)"
        if c["welch_p"] < 0.05 or c["mw_p"] < 0.05:
            return "not clearly apart (only one of the two tests rejects equality)"
        return (f"not distinguishable with {a.seeds} seeds (power {c['power']:.2f}; "
                f"{c['seeds_needed']} seeds a group would tell a difference of this size "
                "apart 80 % of the time)")
    start_alike = not apart(ci)
    end_apart = apart(cf)
    w(f"- Start: generation 0's best differs by {ci['diff']:+.0f} N: {verdict(ci)}. "
      + (f"No difference is shown, as in the paper, where the groups start alike; not showing "
         f"a difference is not showing none: the 95 % interval of the difference, "
         f"[{ci['diff_ci'][0]:+.0f}, {ci['diff_ci'][1]:+.0f}] N, bounds it."
         if start_alike else "The groups do not start alike here."))
    w(f"- End: the final best differs by {cf['diff']:+.0f} N: {verdict(cf)}."
      + ((" The elderly end " + ("higher" if mf_e > mf_a else "lower") + ".") if end_apart
         else ""))
    if not start_alike:
        def head_stats(g):
            ss = [r["summary"]["initial_best"] for r in runs[g]]
            hh = [float(x["head_impact_speed"]) for x in ss
                  if num(x["links"]["head"]["first_impact"]) is not None]
            hic = statistics.fmean(float(x["hic15"]) for x in ss)
            return len(hh), len(ss), (statistics.fmean(hh) if hh else 0.0), hic
        ne, te, ve, he = head_stats(g_e)
        na, ta, va, ha = head_stats(g_a)
        w(f"- **This differs from the paper**, where both groups start at about the same damage. "
          f"Here generation 0's best falls differ mostly at the head, the link with the largest "
          f"weight in D (3 per kN): the elderly head hits the floor in {ne} of {te} seeds at "
          f"{ve:.1f} m/s on average (HIC15 {he:.0f}), the adult head in {na} of {ta} at "
          f"{va:.1f} m/s (HIC15 {ha:.0f}). A likely reason (not tested here): within the "
          "elderly table's narrow, flexed-only ranges a random reflex has fewer ways to keep "
          "the head up; the paper does not describe its initial population or damage weights "
          "in enough detail to tell whether its random falls were gentler.")
    paper_agrees = end_apart and mf_e > mf_a
    if paper_agrees:
        w("- This is the paper's conclusion: the elderly end with higher damage than the adults.")
    elif mf_e > mf_a:
        fe = sorted(r["final"] for r in runs[g_e])
        fa = sorted(r["final"] for r in runs[g_a])
        w(f"- **Only in part as in the paper**, where the elderly end with higher damage than the "
          f"adults: here they end higher on average ({mf_e - mf_a:+.0f} N), but by less than "
          f"the spread across seeds, which is wide: the runs settle at different levels "
          f"(final D per seed: elderly {fe[0]:.0f} .. {fe[-1]:.0f}, adult "
          f"{fa[0]:.0f} .. {fa[-1]:.0f} N). With {a.seeds} seeds a group this run cannot tell "
          "the groups apart at the end; more seeds would.")
    else:
        w("- **This differs from the paper**, where the elderly end with higher damage than the "
          "adults. " + ("Here the elderly end *lower*. " if mf_e < mf_a else "") +
          "Likely reasons (not tested one by one here): the elderly table's four flexed-only ranges (knee "
          "never straighter than 32°, hips and trunk flexed, Table 1) make a crouched stance "
          "whose centre of mass starts lower, so the fall carries less energy to the floor; "
          "the adult's wider ranges give more room to break the fall but also to fall from "
          "higher. The paper's body, damage weights and floor are not given in enough detail "
          "to match them (our D weights each link by 1/tolerance, docs in the scenario file), "
          "and " + ("a 30-generation run has not converged (Figure 2 still falls), so the end "
                    "point is not the paper's 500th generation." if a.gens < 500 else
                    "D depends on the floor stiffness, which the paper does not give."))
    w("")

    # (3) the ranges change the motion
    w("## 3. The ranges change the motion\n")
    w("![Figure 3](fig3-head.png)\n")
    w("*Figure 3: height of the head link's origin (the neck joint) over time, generation 0's "
      "best and the final best, the representative seed of each group (the median final D).*\n")
    w("| fall | seed | D | links hitting the floor (in order) | head impact speed (m/s) | "
      "HIC15 | head peak force (N) | end (s) | pelvis at the end (x, z m) |")
    w("|---|---|---|---|---|---|---|---|---|")
    for fig, name, traj, g, which in falls:
        s = rep[g]["summary"]["initial_best" if which == "initial" else "final_best"]
        hits = touched(s)
        head = s["links"].get("head", {})
        hspeed = s.get("head_impact_speed")
        hit_head = num(head.get("first_impact")) is not None
        root = s["final_root"].strip("[]").split(",")
        speed = f"{float(hspeed):.2f}" if hit_head else "no touch"
        w(f"| {LABEL.get(g, g)}, {'generation 0' if which == 'initial' else 'final'} | "
          f"{rep[g]['seed']} | {float(s['damage']):.0f} | {', '.join(hits) or '(none)'} | "
          f"{speed} | {float(s['hic15']):.0f} | {float(head.get('peak_force', 0)):.0f} | "
          f"{float(s['end_time']):.2f} | {float(root[0]):.2f}, {float(root[2]):.2f} |")
    w("\nFinal poses of the same falls (degrees):\n")
    w("| fall | " + " | ".join(POSE_DOFS) + " |")
    w("|---|" + "---|" * len(POSE_DOFS))
    for fig, name, traj, g, which in falls:
        s = rep[g]["summary"]["initial_best" if which == "initial" else "final_best"]
        w(f"| {LABEL.get(g, g)}, {'gen. 0' if which == 'initial' else 'final'} | " +
          " | ".join(f"{float(s['final_pose'][d]):.0f}" for d in POSE_DOFS) + " |")
    w("\nOver all seeds (mean ± sd):\n")
    w("| group | best | HIC15 | head touches in | head impact speed (m/s) | links hitting the floor |")
    w("|---|---|---|---|---|---|")
    for g in a.groups:
        for which in ("initial_best", "final_best"):
            ss = [r["summary"][which] for r in runs[g]]
            hic = [float(s["hic15"]) for s in ss]
            hh = [s for s in ss if num(s["links"]["head"]["first_impact"]) is not None]
            sp = [float(s["head_impact_speed"]) for s in hh]
            nl = [len(touched(s)) for s in ss]
            w(f"| {LABEL.get(g, g)} | {'generation 0' if which == 'initial_best' else 'final'} | "
              f"{fmt(*mean_sd(hic))} | {len(hh)} of {len(ss)} seeds | "
              f"{fmt(*mean_sd(sp), 2) if sp else '-'} | {fmt(*mean_sd(nl), 1)} |")
    w("")
    for fig, name, traj, g, which in falls:
        n = fig.split("-")[0][3:]
        w(f"![Figure {n}]({fig}/filmstrip.png)\n")
        w(f"*Figure {n}: {LABEL.get(g, g)}, {'generation 0' if which == 'initial' else 'final'} "
          f"best (seed {rep[g]['seed']}), every 250 ms. Files: `{fig}/trajectory.csv`, "
          f"`{fig}/trajectory.bvh`, `{fig}/report.yaml`.*\n")
    write_ranges_section(w, a, runs)
    w("## Notes\n")
    w("- D, HIC and impact forces depend on the floor's stiffness and damping (5e4 N/m and "
      "150 N s/m per contact-box corner); compare numbers across runs of the same scenario only.")
    w("- Figure 3 plots the head link's origin (the neck joint), which the trajectory records; "
      "the skull is some 0.1-0.2 m above it.")
    w("- Every run is deterministic: the same seed gives the same fitness.csv and best.yaml "
      "for any thread count, and after an interruption and `--resume`.")
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
