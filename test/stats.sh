#!/bin/sh
# The statistics of the paper's reports (scripts/stats.py) against SciPy (test/test_stats.py).
PY=${TN_PYTHON:-.venv/bin/python}
[ -x "$PY" ] || { echo "skipped: no Python at $PY (run scripts/setup.sh)"; exit 77; }
"$PY" -c 'import scipy, pytest, numpy' 2>/dev/null ||
    { echo "skipped: scipy, pytest or numpy missing in the venv (run scripts/setup.sh)"; exit 77; }
exec "$PY" -m pytest -q -p no:cacheprovider test/test_stats.py
