#!/bin/sh
# The sensitivity of the paper's second conclusion (the groups start alike and end apart) to
# what the paper leaves open: the paper's experiment (scripts/paper.sh) once for the paper's
# push, once for each variant in models/scenarios/sensitivity/, and once with one stance for both
# groups (stance-shared: the adults start from the elderly stance,
# models/ranges/adult-30-50-elderly-stance.yaml) and once with an initial population near the
# stance (init-stance: models/ga/near-stance.yaml), both age groups each, then DIR/sensitivity.md
# with every variant's start and end differences and a verdict.
#
#   scripts/sensitivity.sh [--seeds N] [--gens N] [--pop N] [--jobs N] [--only NAME]
#                          [--full PAPERDIR] [-o DIR]
#
# Default: 10 seeds x 100 generations of 30 per group and variant, into out/sensitivity. Runs
# already there are reused or resumed, as paper.sh does, so a stopped study continues where it
# was. --only runs one variant (a file name without .yaml, or "baseline"). --full names a longer
# run of the baseline (a scripts/paper.sh folder, e.g. of `--full --seeds 20`): the report then
# tests its groups at this study's generation count and at its end, to show the count is enough.
set -u
OUT=out/sensitivity
SEEDS=10
GENS=100
POP=30
JOBS=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
ONLY=""
FULL=""
die() { echo "sensitivity: $*" >&2; exit 1; }
usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
    case $1 in
    --seeds | --gens | --pop | --jobs | --only | --full | -o)
        [ $# -ge 2 ] || die "$1 needs a value"
        case $1 in
        --seeds) SEEDS=$2 ;; --gens) GENS=$2 ;; --pop) POP=$2 ;; --jobs) JOBS=$2 ;;
        --only) ONLY=$2 ;; --full) FULL=$2 ;; -o) OUT=$2 ;;
        esac
        shift ;;
    -h | --help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
    esac
    shift
done
variants="baseline stance-shared init-stance"
for f in models/scenarios/sensitivity/*.yaml; do variants="$variants $(basename "$f" .yaml)"; done
if [ -n "$ONLY" ]; then
    echo " $variants " | grep -q " $ONLY " || die "no variant '$ONLY' (the variants: $variants)"
    variants=$ONLY
fi
for v in $variants; do
    s=models/scenarios/sensitivity/$v.yaml groups="elderly-65-85 adult-30-50" ga=""
    case $v in
    baseline) s=models/scenarios/paper-push.yaml ;;
    stance-shared) s=models/scenarios/paper-push.yaml groups="elderly-65-85 adult-30-50-elderly-stance" ;;
    init-stance) s=models/scenarios/paper-push.yaml ga=models/ga/near-stance.yaml ;;
    esac
    echo "sensitivity: $v ($s; $groups)"
    sh scripts/paper.sh --seeds "$SEEDS" --gens "$GENS" --pop "$POP" --jobs "$JOBS" \
        --scenario "$s" --groups "$groups" ${ga:+--ga "$ga"} -o "$OUT/$v" ||
        die "$v stopped; run the same command again to resume"
done
[ -z "$FULL" ] || [ -d "$FULL/runs" ] || die "--full: no runs in $FULL"
python3 scripts/sensitivity_report.py --out "$OUT" ${FULL:+--full "$FULL"} || die "the report failed"
echo "sensitivity: -> $OUT/sensitivity.md"
