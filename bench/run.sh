#!/bin/sh
# Runs every benchmark program given as an argument, then every bench/*.py with the project's
# Python (.venv/bin/python, or TN_PYTHON), then every bench/*.sh script (exit 77: skipped).
# Programs share results through TN_BENCH_DIR ($B/bench).
# A missing Python or Python package makes its rows print "skipped", never a failure.
B=${B:-build}
TN_BENCH_DIR=${TN_BENCH_DIR:-$B/bench}
export TN_BENCH_DIR
PY=${TN_PYTHON:-.venv/bin/python}
mkdir -p "$TN_BENCH_DIR" || exit 1
status=0
for p in "$@"; do
    "$p" || { echo "bench: $p failed"; status=1; }
done
for s in bench/*.py; do
    [ -f "$s" ] || continue
    if [ -x "$PY" ]; then
        "$PY" "$s" || { echo "bench: $s failed"; status=1; }
    else
        echo "$s: skipped: no Python at $PY (run scripts/setup.sh)"
    fi
done
for s in bench/*.sh; do
    [ "$s" = bench/run.sh ] && continue
    [ -f "$s" ] || continue
    sh "$s"; rc=$?
    [ $rc -eq 0 ] || [ $rc -eq 77 ] || { echo "bench: $s failed"; status=1; }
done
exit $status
