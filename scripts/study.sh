#!/bin/sh
# The example study (models/studies/push-directions.yaml, 360 falls): the sweep into out/study
# (or the folder given), then its report with pictures (scripts/study_report.py, gnuplot) and a
# filmstrip of one fall (tentou-view). Run by `make study`; an interrupted sweep resumes.
set -eu
cd "$(dirname "$0")/.."
B=${B:-build}
out=${1:-out/study}
study=models/studies/push-directions.yaml
command -v gnuplot >/dev/null || { echo "study: gnuplot is missing: run scripts/setup.sh" >&2; exit 1; }
mkdir -p "$out"
start=$(date +%s.%N)
"$B/bin/tentou" sweep "$study" -o "$out" --resume
secs=$(echo "$start $(date +%s.%N)" | awk '{ printf "%.1f", $2 - $1 }')
film=""
traj="$out/falls/000092/trajectory.csv"   # elderly, 1.70 m, pushed backward with 1000 N
if [ -x "$B/bin/tentou-view" ] && [ -f "$traj" ]; then
    GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} "$B/bin/tentou-view" --offscreen "$traj" \
        --filmstrip "$out/filmstrip.png" --every 250 >/dev/null 2>&1 && film=filmstrip.png ||
        echo "study: no filmstrip (the offscreen renderer failed)" >&2
fi
threads=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
python3 scripts/study_report.py "$out" --seconds "$secs" --threads "$threads" --filmstrip "$film"
echo "study: $out/report.md (the table: $out/falls.csv, its schema: $out/falls.schema.json)"
