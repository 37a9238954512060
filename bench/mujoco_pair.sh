#!/bin/sh
# tentou's fall step against MuJoCo's, both in C loops in one process, in paired rounds
# (bench/mujoco/fall_pair.c), built against the headers and libmujoco.so of the mujoco wheel in
# the project's venv. Steps the model, stance and push that bench/mujoco_fall.py writes
# (fall.mjb, fall_start.txt). Exit 77 (skipped) without them or without mujoco.
B=${B:-build}
DIR=${TN_BENCH_DIR:-$B/bench}
PY=${TN_PYTHON:-.venv/bin/python}
echo "tentou against MuJoCo in one process"
skip() { echo "  skipped: $1"; exit 77; }
[ -f "$DIR/fall.mjb" ] && [ -f "$DIR/fall_start.txt" ] || skip "run bench/mujoco_fall.py first"
[ -f "$B/lib/libtentou.a" ] || skip "no $B/lib/libtentou.a (make bench builds it)"
MJ=$("$PY" -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))' 2>/dev/null) ||
    skip "no mujoco for $PY"
LIB=$(ls "$MJ"/libmujoco.so* 2>/dev/null | head -n 1)
[ -n "$LIB" ] && [ -d "$MJ/include/mujoco" ] ||
    skip "the mujoco wheel has no libmujoco.so and headers"
${CC:-cc} -std=c99 -D_POSIX_C_SOURCE=200809L -O2 -Wall -Wextra -Werror -Iinclude -I"$MJ/include" \
    -o "$B/bench/fall_pair" bench/mujoco/fall_pair.c "$B/lib/libtentou.a" "$LIB" \
    -Wl,-rpath,"$MJ" -lyaml -lexpat -lpthread -lm || exit 1
"$B/bench/fall_pair" "$DIR/fall.mjb" "$DIR/fall_start.txt"
