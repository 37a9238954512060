#!/bin/sh
# `tentou batch --shared LIST`: two evolve lines (the elderly and the adult range tables) run at
# once on one set of lanes write every file the same two `tentou evolve` commands write alone,
# byte for byte but for the search time (fitness.csv's seconds column, summary.yaml's wall_time
# and evaluations_per_second, the checkpoint's seconds and checksum) and the checkpoint's
# threads (informative: the GA's own thread); a line's `> LOG` gets its run's messages and
# progress. Stopped by --gens and resumed to more generations by a list of `--resume DIR`
# lines, both end as the straight runs. A line that cannot share -- another scenario, a command
# other than evolve -- is refused naming LIST:line, non-zero, before anything is written.
B=${B:-build}
T="$B/bin/tentou"
S=models/scenarios/paper-push.yaml
E=models/ranges/elderly-65-85.yaml
A=models/ranges/adult-30-50.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-shared-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ "${SAN:-0}" = 1 ]; then gens=2; more=3; else gens=3; more=5; fi
opts="--pop 8 --threads 2"

# every file of run folder $1 equal to $2's, the timing left out
same_run() {
    (cd "$1" && find . -type f | sort) >"$dir/files1"
    (cd "$2" && find . -type f | sort) >"$dir/files2"
    cmp -s "$dir/files1" "$dir/files2" ||
        { fail "$1 and $2 hold other files"; diff "$dir/files1" "$dir/files2"; }
    while read -r f; do
        case $f in
        ./fitness.csv) filter() { cut -d, -f1-6 "$1"; } ;;
        ./summary.yaml) filter() { grep -v '^wall_time:\|^evaluations_per_second:' "$1"; } ;;
        ./checkpoint.ga) filter() { grep -v '^seconds \|^checksum \|^threads ' "$1"; } ;;
        ./run.args) [ "${3:-}" = resumed ] && continue; filter() { cat "$1"; } ;;
        *) filter() { cat "$1"; } ;;
        esac
        filter "$1/$f" >"$dir/x"
        filter "$2/$f" >"$dir/y"
        cmp -s "$dir/x" "$dir/y" ||
            { fail "$f of $1 differs from $2's"; diff "$dir/x" "$dir/y" | head -5; }
        [ -s "$dir/x" ] || fail "$1/$f is empty"
    done <"$dir/files1"
}

# ---- two runs at once on shared lanes, then the same two alone ----
cat >"$dir/list" <<EOF
# the paper's two groups, on one set of lanes
evolve $S --ranges $E $opts --gens $gens --seed 3 -o $dir/shared/elderly > $dir/elderly.log

evolve $S --ranges $A $opts --gens $gens --seed 5 -o $dir/shared/adult
EOF
mkdir -p "$dir/shared" "$dir/alone"
"$T" batch --shared --threads 2 "$dir/list" >"$dir/out" 2>"$dir/err" ||
    { cat "$dir/out" "$dir/err"; fail "batch --shared failed"; }
# shellcheck disable=SC2086
"$T" evolve $S --ranges $E $opts --gens $gens --seed 3 -o "$dir/alone/elderly" >/dev/null 2>&1 ||
    fail "evolve (elderly) failed"
# shellcheck disable=SC2086
"$T" evolve $S --ranges $A $opts --gens $gens --seed 5 -o "$dir/alone/adult" >/dev/null 2>&1 ||
    fail "evolve (adult) failed"
for g in elderly adult; do same_run "$dir/shared/$g" "$dir/alone/$g"; done
[ "$(wc -l <"$dir/shared/adult/fitness.csv")" -eq $((gens + 2)) ] || fail "fitness.csv's rows"
grep -q "^evolve: D .* -> $dir/shared/elderly\$" "$dir/elderly.log" || fail "no summary in the log"
grep -q "^generation 0/$gens: best damage" "$dir/elderly.log" || fail "no progress in the log"
grep -q "^evolve: D .* -> $dir/shared/adult\$" "$dir/out" || fail "no summary of the adult run"
grep -q "^batch: all 2 runs done: $((2 * gens + 2)) generations" "$dir/err" ||
    fail "no closing progress line: $(cat "$dir/err")"
grep -q "shared worker" "$dir/err" || fail "the adult run does not say it runs on shared lanes"

# ---- stopped after $gens generations (the runs above), resumed to $more: the straight runs ----
cat >"$dir/resume" <<EOF
evolve --resume $dir/shared/elderly --gens $more >> $dir/elderly.log
evolve --resume $dir/shared/adult --gens $more
EOF
"$T" batch --shared --threads 2 "$dir/resume" >"$dir/out" 2>"$dir/err" ||
    { cat "$dir/out" "$dir/err"; fail "batch --shared of --resume lines failed"; }
grep -q "resuming $dir/shared/adult at generation $gens of $more" "$dir/err" ||
    fail "no 'resuming' message: $(cat "$dir/err")"
# a resumed run names its files as run.args holds them, absolute: so do these
# shellcheck disable=SC2086
"$T" evolve "$PWD/$S" --ranges "$PWD/$E" $opts --gens $more --seed 3 \
    -o "$dir/alone/elderly$more" >/dev/null 2>&1 || fail "evolve (elderly, $more) failed"
# shellcheck disable=SC2086
"$T" evolve "$PWD/$S" --ranges "$PWD/$A" $opts --gens $more --seed 5 \
    -o "$dir/alone/adult$more" >/dev/null 2>&1 || fail "evolve (adult, $more) failed"
# run.args keeps the options the run was started with (--gens $gens), as evolve's resume does
for g in elderly adult; do same_run "$dir/shared/$g" "$dir/alone/$g$more" resumed; done

# ---- lines that cannot share: refused, naming LIST:line, before anything is written ----
refused() { # name, pattern; the list in $dir/bad
    if "$T" batch --shared "$dir/bad" >"$dir/out" 2>"$dir/err"; then
        fail "$1: exit 0"
    elif ! grep -q -- "$2" "$dir/err"; then
        fail "$1: no '$2' in: $(cat "$dir/err")"
    fi
    [ -d "$dir/new1" ] && fail "$1: a run was started"
    rm -rf "$dir/new1"
}
cat >"$dir/bad" <<EOF
evolve $S --ranges $E --pop 8 --gens 1 -o $dir/new1
evolve models/scenarios/sensitivity/kv-double.yaml --ranges $A --pop 8 --gens 1 -o $dir/new2
EOF
refused "another scenario" "$dir/bad:2: error: its scenario differs from line 1's"
cat >"$dir/bad" <<EOF
evolve $S --ranges $E --pop 8 --gens 1 -o $dir/new1

fall $S -o $dir/fall
EOF
refused "a fall line" "$dir/bad:3: error: 'fall' is not an evolve line"
cat >"$dir/bad" <<EOF
evolve $S --ranges $E --pop 8 --gens 1 -o $dir/new1
evolve $S --ranges $A --pop 8 --gens 1 -o $dir/new1
EOF
refused "one folder twice" "$dir/bad:2: error: its output folder"
"$T" batch --threads 2 "$dir/bad" >/dev/null 2>"$dir/err" && fail "--threads without --shared"
grep -q "needs --shared\|(--shared)" "$dir/err" || fail "no word on --threads: $(cat "$dir/err")"
echo "2 runs on shared lanes = alone ($gens generations), resumed to $more = straight"
[ "$fails" -eq 0 ]
