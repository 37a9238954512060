#!/bin/sh
# The paper's experiment, reproduced (make paper): the reflex evolved for the elderly
# (models/ranges/elderly-65-85.yaml) and the adult (models/ranges/adult-30-50.yaml) range tables
# over several seeds, then Figures 2-7 and report.md in one folder.
#
#   scripts/paper.sh [--full] [--seeds N] [--gens N] [--pop N] [--threads N] [-o DIR]
#
# Default: the quick run, 5 seeds x 30 generations of 30; --full runs the paper's 500
# generations. Runs already in DIR/runs are reused: a complete one is skipped, an interrupted
# or shorter one is resumed (so --full extends a quick run). Needs gnuplot and python3
# (scripts/setup.sh installs them); the filmstrips need tentou-view (OSMesa).
set -u
OUT=out/paper
SEEDS=5
GENS=30
POP=30
THREADS=0
MODE=quick
B=${B:-build}
T="$B/bin/tentou"
V="$B/bin/tentou-view"
SCENARIO=models/scenarios/paper-push.yaml
GROUPS_="elderly-65-85 adult-30-50"

die() { echo "paper: $*" >&2; exit 1; }
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; }
num() { case $2 in '' | *[!0-9]*) die "$1 needs a non-negative integer, not '$2'" ;; esac; }

while [ $# -gt 0 ]; do
    case $1 in
    --full) MODE=full; GENS=500 ;;
    --seeds) [ $# -ge 2 ] || die "--seeds needs a value"; num --seeds "$2"; SEEDS=$2; shift ;;
    --gens) [ $# -ge 2 ] || die "--gens needs a value"; num --gens "$2"; GENS=$2; MODE=custom; shift ;;
    --pop) [ $# -ge 2 ] || die "--pop needs a value"; num --pop "$2"; POP=$2; shift ;;
    --threads) [ $# -ge 2 ] || die "--threads needs a value"; num --threads "$2"; THREADS=$2; shift ;;
    -o) [ $# -ge 2 ] || die "-o needs a folder"; OUT=$2; shift ;;
    -h | --help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
    esac
    shift
done
[ "$SEEDS" -ge 2 ] || die "--seeds must be at least 2 (the report gives the spread over seeds)"
[ -x "$T" ] || die "$T is missing: run make first"
command -v gnuplot >/dev/null || die "gnuplot is missing: run scripts/setup.sh"
command -v python3 >/dev/null || die "python3 is missing: run scripts/setup.sh"
mkdir -p "$OUT/runs" || die "cannot create $OUT"

# ---- the runs ----
start=$(date +%s)
for g in $GROUPS_; do
    s=1
    while [ "$s" -le "$SEEDS" ]; do
        dir="$OUT/runs/$g/seed$s"
        mkdir -p "$OUT/runs/$g"
        if [ -f "$dir/summary.yaml" ] && grep -qx "generations: $GENS" "$dir/summary.yaml" &&
           grep -qx "population: $POP" "$dir/summary.yaml"; then
            echo "paper: $g seed $s: done already ($dir)"
        elif [ -f "$dir/checkpoint.ga" ]; then
            echo "paper: $g seed $s: resuming $dir to $GENS generations"
            "$T" evolve --resume "$dir" --gens "$GENS" --threads "$THREADS"
            rc=$?
            [ "$rc" -eq 0 ] || { echo "paper: stopped ($g seed $s, exit $rc); run again to resume" >&2; exit "$rc"; }
        else
            echo "paper: $g seed $s: evolving $POP x $GENS -> $dir"
            rm -rf "$dir"
            "$T" evolve "$SCENARIO" --ranges "models/ranges/$g.yaml" --pop "$POP" --gens "$GENS" \
                --seed "$s" --threads "$THREADS" -o "$dir"
            rc=$?
            [ "$rc" -eq 0 ] || { echo "paper: stopped ($g seed $s, exit $rc); run again to resume" >&2; exit "$rc"; }
        fi
        s=$((s + 1))
    done
done
elapsed=$(($(date +%s) - start))

# ---- numbers, figure data, report ----
python3 scripts/paper_report.py --out "$OUT" --mode "$MODE" --seeds "$SEEDS" --gens "$GENS" \
    --pop "$POP" --groups $GROUPS_ --elapsed "$elapsed" || die "the report failed"

# ---- figures ----
gnuplot -e "dir='$OUT'" scripts/plot_damage.gp || die "Figure 2 failed"
gnuplot -e "dir='$OUT'" scripts/plot_head.gp || die "Figure 3 failed"
# Figures 4-7: the representative falls (listed by the report script), filmstrips every 250 ms
while read -r fig name traj; do
    mkdir -p "$OUT/$fig"
    cp "$traj" "$OUT/$fig/trajectory.csv"
    cp "$(dirname "$traj")/trajectory.bvh" "$OUT/$fig/trajectory.bvh"
    cp "$(dirname "$traj")/report.yaml" "$OUT/$fig/report.yaml"
    if [ -x "$V" ]; then
        "$V" --offscreen "$traj" --filmstrip "$OUT/$fig/filmstrip.png" --every 250 >/dev/null ||
            echo "paper: warning: no filmstrip for $name (tentou-view failed)" >&2
    else
        echo "paper: warning: $V is missing: no filmstrip for $name" >&2
    fi
done <"$OUT/data/falls.txt"
echo "paper: $MODE run ($SEEDS seeds x $GENS generations of $POP) -> $OUT/report.md"
