#!/bin/sh
# The example study (models/studies/push-directions.yaml, 360 falls): the sweep into out/study
# (or the folder given), with the filmstrips the sweep draws of its kept falls, then its report
# with pictures (scripts/study_report.py, gnuplot). Run by `make study`; an interrupted sweep
# resumes.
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
strip="$out/falls/000092/filmstrip.png"   # elderly, 1.70 m, pushed backward with 1000 N
if [ -f "$strip" ]; then                  # drawn by the sweep (outputs: filmstrip)
    cp "$strip" "$out/filmstrip.png" && film=filmstrip.png
else
    echo "study: no filmstrip (the sweep could not draw it)" >&2
fi
threads=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
python3 scripts/study_report.py "$out" --seconds "$secs" --threads "$threads" --filmstrip "$film"
echo "study: $out/report.md (the table: $out/falls.csv, its schema: $out/falls.schema.json)"
