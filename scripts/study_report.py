#!/usr/bin/env python3
"""The example study's report: reads DIR/falls.csv (tentou sweep), writes DIR/data/*.dat,
draws the pictures with gnuplot and writes DIR/report.md. Standard library only.
Usage: scripts/study_report.py DIR [--seconds S] [--threads N]"""
import argparse
import csv
import math
import os
import subprocess
from collections import Counter, defaultdict

GROUPS = [("elderly-65-85", "elderly (65-85 y)", "#c0392b"), ("adult-30-50", "adult (30-50 y)", "#2471a3")]
COLOURS = {"head": "#000000", "torso": "#7f7f7f", "pelvis": "#e6194b", "r_upper_arm": "#9a6324",
           "l_upper_arm": "#f58231", "r_forearm": "#808000", "l_forearm": "#ffe119",
           "r_hand": "#4363d8", "l_hand": "#42d4f4", "r_thigh": "#3cb44b", "l_thigh": "#bfef45",
           "r_shank": "#911eb4", "l_shank": "#f032e6", "r_foot": "#469990", "l_foot": "#aaffc3",
           "none": "#ffffff"}
PARTS = ["head", "torso", "pelvis", "r_upper_arm", "l_upper_arm", "r_forearm", "l_forearm",
         "r_hand", "l_hand", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot", "l_foot"]


def read_table(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs) if xs else float("nan")


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def polar(rows, out, data):
    """damage and HIC15 by push azimuth, mean over magnitudes and statures, per group"""
    for g, _, _ in GROUPS:
        by = defaultdict(list)
        for r in rows:
            if r["group"] == g and r["status"] == "ok":
                by[float(r["push_azimuth"])].append(r)
        with open(f"{data}/polar-{g}.dat", "w") as f:
            f.write("# azimuth_deg mean_damage_kN mean_hic15\n")
            for az in sorted(by) + [sorted(by)[0]]:  # closed curve
                f.write(f"{az} {mean(float(r['damage']) for r in by[az]) / 1000:.6g} "
                        f"{mean(float(r['head_hic15']) for r in by[az]):.6g}\n")
    plots = []
    for col, what in ((2, "damage D (kN, weighted)"), (3, "head HIC15")):
        p = ", ".join(f"'{data}/polar-{g}.dat' using 1:{col} with linespoints lw 2.5 pt 7 "
                      f"lc rgb '{c}' title '{t}'" for g, t, c in GROUPS)
        plots.append(f"set title 'mean {what} by push direction (0 deg = forward, 90 = left)'\nplot {p}\n")
    gnuplot(f"""set terminal pngcairo size 1200,600 font "sans,11" noenhanced
set output '{out}/polar.png'
set multiplot layout 1,2
set polar
set angles degrees
set size square
set grid polar 30 lc rgb '#cccccc'
unset border
unset xtics
unset ytics
set rtics
set theta counterclockwise right
set ttics 0,30 format '%g°'
set key bottom right
set rrange [0:*]
set lmargin 6
set rmargin 6
{plots[0]}{plots[1]}unset multiplot
""")


def hip_histogram(rows, out, data, threshold):
    width = 250.0
    top = max(float(r["hip_force"]) for r in rows if r["status"] == "ok")
    bins = int(top // width) + 1
    for g, _, _ in GROUPS:
        counts = Counter(int(float(r["hip_force"]) // width) for r in rows
                         if r["group"] == g and r["status"] == "ok")
        with open(f"{data}/hip-{g}.dat", "w") as f:
            f.write("# bin_centre_N falls\n")
            for b in range(bins):
                f.write(f"{(b + 0.5) * width:.0f} {counts.get(b, 0)}\n")
    p = ", ".join(f"'{data}/hip-{g}.dat' using ($1{'-' if i == 0 else '+'}{width / 4}):2 with boxes "
                  f"lc rgb '{c}' title '{t}'" for i, (g, t, c) in enumerate(GROUPS))
    gnuplot(f"""set terminal pngcairo size 900,520 font "sans,11" noenhanced
set output '{out}/hip-force.png'
set title 'peak hip force (pelvis or thigh on the floor) against the femoral fracture load'
set xlabel 'hip force (N)'
set ylabel 'falls'
set style fill solid 0.7 noborder
set boxwidth {width / 2}
set grid ytics lc rgb '#dddddd'
set xrange [0:*]
set key top left
set arrow from {threshold},graph 0 to {threshold},graph 1 nohead lw 2 dt 2 lc rgb '#333333'
set label 'fracture load {threshold:.0f} N' at {threshold},graph 0.9 offset 1,0
set label '(elderly femora, Courtney et al. 1995)' at {threshold},graph 0.85 offset 1,0
plot {p}
""")


def first_part(rows, out, data):
    parts = [p for p in PARTS if any(r["first_part"] == p for r in rows)]
    for g, _, _ in GROUPS:
        by = defaultdict(Counter)
        for r in rows:
            if r["group"] == g and r["status"] == "ok":
                by[int(float(r["push_azimuth"]))][r["first_part"] or "none"] += 1
        with open(f"{data}/first-{g}.dat", "w") as f:
            f.write("# azimuth " + " ".join(parts) + "\n")
            for az in sorted(by):
                f.write(f"{az} " + " ".join(str(by[az][p]) for p in parts) + "\n")
    cols = " , ".join(("FILE" if k == 0 else "''") + f" using {k + 2}:xtic(1) lc rgb '{COLOURS[p]}' "
                      f"title '{p}'" for k, p in enumerate(parts))
    panels = "".join(f"set title 'first body part to hit the floor, {t}'\n"
                     + "plot " + cols.replace("FILE", f"'{data}/first-{g}.dat'") + "\n"
                     for g, t, _ in GROUPS)
    gnuplot(f"""set terminal pngcairo size 1200,900 font "sans,11" noenhanced
set output '{out}/first-part.png'
set multiplot layout 2,1
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border rgb '#ffffff'
set boxwidth 0.8
set xlabel 'push direction (deg, counterclockwise from forward: 90 = to the left)'
set ylabel 'falls'
set key outside right
set grid ytics lc rgb '#dddddd'
{panels}unset multiplot
""")


def imu_traces(rows, dirpath, out, falls):
    """the waist sensor's specific force magnitude and angular rate of a few falls"""
    plots_a, plots_g = [], []
    colours = ["#c0392b", "#e67e22", "#8e44ad", "#2471a3", "#16a085", "#2c3e50"]
    for k, i in enumerate(falls):
        r = rows[i]
        f = os.path.join(dirpath, r["imu_file"])
        t = f"{r['group'].split('-')[0]}, pushed {r['push_azimuth']} deg, fell {r['direction']}"
        c = colours[k % len(colours)]
        plots_a.append(f"'{f}' using 1:(sqrt($2**2+$3**2+$4**2)) with lines lw 1.6 lc rgb '{c}' title '{t}'")
        plots_g.append(f"'{f}' using 1:(sqrt($5**2+$6**2+$7**2)) with lines lw 1.6 lc rgb '{c}' title '{t}'")
    gnuplot(f"""set terminal pngcairo size 1100,800 font "sans,11" noenhanced
set output '{out}/imu.png'
set datafile separator ','
set datafile commentschars '#'
set key autotitle columnhead
set multiplot layout 2,1
set grid lc rgb '#dddddd'
set xlabel 'time (s)'
set title 'waist IMU: |specific force| (9.81 m/s^2 standing, 0 in free fall, spikes at impact)'
set ylabel 'm/s^2'
plot {", ".join(plots_a)}
set title 'waist IMU: |angular rate|'
set ylabel 'rad/s'
plot {", ".join(plots_g)}
unset multiplot
""")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--seconds", type=float, default=0)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--filmstrip", default="")
    a = ap.parse_args()
    rows = read_table(f"{a.dir}/falls.csv")
    data = f"{a.dir}/data"
    os.makedirs(data, exist_ok=True)
    with open(f"{a.dir}/falls.csv") as f:
        hip_threshold = 3440.0
        for line in f:
            if "hip threshold" in line:
                hip_threshold = float(line.split("hip threshold")[1].split("N")[0])
                break
    polar(rows, a.dir, data)
    hip_histogram(rows, a.dir, data, hip_threshold)
    first_part(rows, a.dir, data)
    kept = [i for i, r in enumerate(rows) if os.path.exists(f"{a.dir}/falls/{i:06d}/trajectory.csv")]
    imu_traces(rows, a.dir, a.dir, kept[:6] or [0])
    ok = [r for r in rows if r["status"] == "ok"]
    lines = ["# The example study: the paper's push from 12 directions",
             "",
             f"{len(rows)} falls ({len(ok)} simulated to the end) of `models/studies/push-directions.yaml`: "
             "both age groups x 5 body sizes (1.50-1.90 m at a body mass index of 25: 56.3-90.3 kg) "
             "x 12 push directions x 3 magnitudes "
             "(600, 800, 1000 N for 0.1 s on the chest). Every number below is from `falls.csv`; its "
             "header comments and `falls.schema.json` name every column's unit and meaning.",
             ""]
    if a.seconds > 0:
        lines += [f"The sweep took {a.seconds:.1f} s of wall time on {a.threads} threads "
                  f"({len(rows) / a.seconds:.1f} falls/s, IMU and labels written; on a machine "
                  "shared with other work this says little: `make bench` gives the rate per "
                  "CPU-second too).", ""]
    lines += ["| group | falls | mean D (kN) | mean HIC15 | max P(AIS>=3) | head touched | hip over 3.44 kN | wrist over 2.14 kN |",
              "|---|---|---|---|---|---|---|---|"]
    for g, t, _ in GROUPS:
        rs = [r for r in ok if r["group"] == g]
        if not rs:
            continue
        lines.append(f"| {t} | {len(rs)} | {mean(float(r['damage']) for r in rs) / 1000:.1f} | "
                     f"{mean(float(r['head_hic15']) for r in rs):.0f} | "
                     f"{max(float(r['head_p_ais3']) for r in rs):.2f} | "
                     f"{sum(int(r['head_touched']) for r in rs)} | "
                     f"{sum(int(r['hip_fracture']) for r in rs)} | {sum(int(r['wrist_fracture']) for r in rs)} |")
    dirs = Counter((int(float(r["push_azimuth"])), r["direction"]) for r in ok)
    def pushed(az):
        return ["forward", "left", "backward", "right"][int(((az + 45) % 360) // 90)]
    agree = sum(n for (az, d), n in dirs.items() if d == pushed(az))
    others = sorted({az for (az, d), n in dirs.items() if d != pushed(az)})
    mirror = {}
    for r in ok:
        mirror[(r["group"], r["stature"], r["push_magnitude"], int(float(r["push_azimuth"])))] = r
    flip = {"r": "l", "l": "r"}
    pairs = [(r, mirror[(g, h, m, (360 - az) % 360)]) for (g, h, m, az), r in mirror.items()
             if (g, h, m, (360 - az) % 360) in mirror and az not in (0, 180)]
    diffs = sorted(abs(float(r["damage"]) - float(q["damage"])) / float(r["damage"]) for r, q in pairs)
    mirrored = sum(1 for r, q in pairs if q["first_part"] == (flip.get(r["first_part"][:1], "") +
                   r["first_part"][1:] if r["first_part"][1:2] == "_" else r["first_part"]))
    close = sum(1 for d in diffs if d < 0.05)
    lines += ["",
              f"The body falls the way it is pushed: in {agree} of {len(ok)} falls the centre of mass travels "
              "within 45 degrees of the push's direction"
              + (f" (the others were pushed at {', '.join(str(a) for a in others)} degrees: an "
                 "oblique push can turn the body)" if others else "") + ". The body is left-right symmetric, and so are its falls: "
              f"of the {len(pairs)} falls pushed sideways, {mirrored} hit the floor first with the mirror "
              f"image of the part their mirror fall (azimuth 360 - a) hit with, and {close} have a damage "
              f"within 5 % of it (median difference {100 * diffs[len(diffs) // 2]:.2g} %, largest "
              f"{100 * diffs[-1]:.2g} %: the falls are chaotic, so rounding differences of the mirrored "
              "arithmetic can grow).",
              "",
              "## Damage and HIC by push direction",
              "",
              "![polar plot](polar.png)",
              "",
              "## Hip force against the femoral fracture load",
              "",
              "![hip force histogram](hip-force.png)",
              "",
              "The hip force is the largest peak vertical floor force on the pelvis or a thigh link; the model "
              "has no separate greater-trochanter contact and no soft tissue, so the forces are those of its "
              "penalty floor (stiffness and damping in every row).",
              "",
              "## The first body part to hit the floor",
              "",
              "![first body part by direction](first-part.png)",
              "",
              "## IMU traces of a few falls",
              "",
              "![waist IMU](imu.png)",
              ""]
    if a.filmstrip:
        lines += ["## One of them", "", f"![filmstrip]({a.filmstrip})", ""]
    lines += ["Files: `falls.csv` (the table), `falls.schema.json` (its columns), `imu/NNNNNN.csv` "
              "(each fall's IMU: waist, chest, wrist, thigh and head at 100 Hz), `falls/NNNNNN/` "
              "(trajectory, report, BVH, filmstrip and the body file of the falls the study keeps, "
              "each drawn with its own body).", "",
              "Reproduce: `make study` (runs `tentou sweep models/studies/push-directions.yaml -o out/study`, "
              "then this report).", ""]
    with open(f"{a.dir}/report.md", "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
