#!/bin/sh
# `tentou evolve` refuses bad input with a clear message and a non-zero exit, never touching a
# run's folder: bad options, a folder holding a run without --resume, a corrupt, truncated or
# foreign checkpoint, a fitness.csv that does not match it, a bad --ga file. Ctrl-C (SIGINT)
# saves, stops with status 130, and --resume completes the run.
B=${B:-build}
T="$B/bin/tentou"
S=models/scenarios/paper-push.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-evolve-err-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
snapshot() { (cd "$1" && find . -type f | sort | xargs cksum) ; }

expect_error() { # pattern, then the arguments
    pat=$1; shift
    if "$T" evolve "$@" >"$dir/out" 2>"$dir/err"; then
        fail "exit 0 for: $*"
    elif ! grep -qi -- "$pat" "$dir/err"; then
        fail "no '$pat' in the message for: $* ($(cat "$dir/err"))"
    fi
}

# bad options
expect_error "needs a SCENARIO" -o "$dir/x"
expect_error "needs an output folder" $S
expect_error "unknown option '--bogus'" $S -o "$dir/x" --bogus
expect_error "--pop: '1' is not an integer in \[2, 100000\]" $S -o "$dir/x" --pop 1
expect_error "--pop: 'ten' is not an integer" $S -o "$dir/x" --pop ten
expect_error "--gens: '-1' is not an integer in \[0, " $S -o "$dir/x" --gens -1
expect_error "--seed: '-3' is not an integer in \[0, " $S -o "$dir/x" --seed -3
expect_error "--threads: 'many' is not an integer in \[0, 4096\]" $S -o "$dir/x" --threads many
expect_error "(see 'tentou evolve --help')" $S -o "$dir/x" --threads many
expect_error "option --pop needs a value" $S -o "$dir/x" --pop
expect_error "cannot" models/scenarios/missing.yaml -o "$dir/x"
printf 'population: 8\nmutaton_prob: 0.1\n' >"$dir/bad-ga.yaml"
expect_error "bad-ga.yaml:2:1: error: unknown key 'mutaton_prob'" $S --ga "$dir/bad-ga.yaml" -o "$dir/x"
printf 'population: 8\ninit_spread: 1.5\n' >"$dir/bad-spread.yaml"
expect_error "bad-spread.yaml:2:14: error: 'init_spread' must be within \[0, 1\]" $S --ga "$dir/bad-spread.yaml" -o "$dir/x"
[ -e "$dir/x" ] && fail "a refused command created its output folder"

# a small complete run to damage
"$T" evolve $S --pop 4 --gens 2 -o "$dir/run" >/dev/null 2>"$dir/err" || { cat "$dir/err"; exit 1; }
snapshot "$dir/run" >"$dir/before"
unchanged() { snapshot "$dir/run" >"$dir/after"; cmp -s "$dir/before" "$dir/after" || fail "the folder changed: $*"; }

expect_error "already holds a run" $S --pop 4 --gens 2 -o "$dir/run"
unchanged "run without --resume"
expect_error "another problem" $S --ranges models/ranges/adult-30-50.yaml -o "$dir/run" --resume
unchanged "checkpoint of another range table"
expect_error "made with population 4, this run has 5" --resume "$dir/run" --pop 5
unchanged "another population"

cp "$dir/run/checkpoint.ga" "$dir/good.ga"
# corrupt: one digit changed in the middle
sed '12s/[0-9]/7/' "$dir/good.ga" >"$dir/run/checkpoint.ga"
cmp -s "$dir/good.ga" "$dir/run/checkpoint.ga" && sed -i '12s/[0-9]/3/' "$dir/run/checkpoint.ga"
snapshot "$dir/run" >"$dir/before"
expect_error "corrupt" --resume "$dir/run"
grep -q "nothing in .* was changed" "$dir/err" || fail "no 'nothing was changed' in: $(cat "$dir/err")"
unchanged "corrupt checkpoint"
# truncated
head -c 300 "$dir/good.ga" >"$dir/run/checkpoint.ga"
snapshot "$dir/run" >"$dir/before"
expect_error "truncated" --resume "$dir/run"
unchanged "truncated checkpoint"
# empty
: >"$dir/run/checkpoint.ga"
snapshot "$dir/run" >"$dir/before"
expect_error "empty" --resume "$dir/run"
unchanged "empty checkpoint"
# a fitness.csv missing the rows the checkpoint has
cp "$dir/good.ga" "$dir/run/checkpoint.ga"
cp "$dir/run/fitness.csv" "$dir/good.csv"
head -2 "$dir/good.csv" >"$dir/run/fitness.csv"
snapshot "$dir/run" >"$dir/before"
expect_error "expected the row of generation 1" --resume "$dir/run"
unchanged "short fitness.csv"
# the genome of generation 0's best is part of the run
cp "$dir/good.csv" "$dir/run/fitness.csv"
mv "$dir/run/initial-best.genome" "$dir/genome"
snapshot "$dir/run" >"$dir/before"
expect_error "generation 0's best genome" --resume "$dir/run"
unchanged "missing genome"
mv "$dir/genome" "$dir/run/initial-best.genome"
# restored, the complete run resumes to the same results
"$T" evolve --resume "$dir/run" >/dev/null 2>"$dir/err" || fail "resume of a complete run: $(cat "$dir/err")"

# Ctrl-C: saves and stops with 130, the message says how to continue; --resume completes it
"$T" evolve $S --pop 4 --gens 200 -o "$dir/int" >/dev/null 2>"$dir/int.err" &
pid=$!
n=0
while [ ! -f "$dir/int/checkpoint.ga" ] && [ "$n" -lt 3000 ]; do sleep 0.02; n=$((n + 1)); done
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT gave exit $rc, not 130"
grep -q "stopped by signal 2 after generation" "$dir/int.err" || fail "no stop message: $(cat "$dir/int.err")"
g=$(sed -n 's/^generation \([0-9]*\)$/\1/p' "$dir/int/checkpoint.ga")
rows=$(($(wc -l <"$dir/int/fitness.csv") - 1))
[ "$rows" -eq $((g + 1)) ] || fail "fitness.csv has $rows rows for checkpoint generation $g"
"$T" evolve --resume "$dir/int" --gens 3 >/dev/null 2>"$dir/err" ||
    { [ "$g" -ge 3 ] || fail "resume after SIGINT: $(cat "$dir/err")"; }
[ "$g" -ge 3 ] || [ -f "$dir/int/summary.yaml" ] || fail "no summary after resuming"
[ "$fails" -eq 0 ]
