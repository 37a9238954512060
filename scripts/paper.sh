#!/bin/sh
# The paper's experiment, reproduced (make paper): the reflex evolved for the elderly
# (models/ranges/elderly-65-85.yaml) and the adult (models/ranges/adult-30-50.yaml) range tables
# over several seeds, then Figures 2-7 and report.md in one folder.
#
#   scripts/paper.sh [--full] [--seeds N] [--gens N] [--pop N] [--jobs N] [--threads N]
#                    [--scenario FILE] [--groups "TABLE TABLE"] [--ga FILE] [--no-mpi]
#                    [--processes] [-o DIR]
#
# Default: the quick run, 5 seeds x 30 generations of 30; --full runs the paper's 500
# generations. The runs go at once, each GA in a thread of one `tentou batch --shared` whose
# --jobs x --threads worker threads (default: one per core x 1) evaluate every run's falls, so
# no core idles at a generation's end or once a run is done (at most 16 runs at a time);
# --processes runs them instead as --jobs processes side by side, each on --threads threads.
# The results are the same bits either way. Runs already in DIR/runs are reused: a complete one
# is skipped, an interrupted or shorter one is resumed (so --full extends a quick run).
# --scenario replaces the paper's push (models/scenarios/paper-push.yaml); --groups the two
# range tables (names in models/ranges/, the elderly one first); --ga a GA parameter file
# (docs/evolve.md) for every run. With an MPI launcher (mpirun) and the MPI build (make MPI=1:
# build-mpi/bin/tentou) the runs go as one MPI job of --jobs ranks, each rank taking whole runs
# (tentou batch; the same results; MPIRUN=srun, say, names another launcher taking -n);
# --no-mpi (or TN_PAPER_MPI=0 in the environment) runs them on this machine as above. Needs
# gnuplot and python3 (scripts/setup.sh installs them); the filmstrips need tentou-view.
set -u
OUT=out/paper
SEEDS=5
GENS=30
POP=30
THREADS=1
JOBS=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
MODE=quick
B=${B:-build}
T="$B/bin/tentou"
V="$B/bin/tentou-view"
SCENARIO=models/scenarios/paper-push.yaml
GA=""
GROUPS_="elderly-65-85 adult-30-50"
MPI=auto
[ "${TN_PAPER_MPI:-1}" != 0 ] || MPI=no
LAUNCHER=processes
M="$B-mpi/bin/tentou"
MPIRUN=${MPIRUN:-mpirun}
SHARED=yes

die() { echo "paper: $*" >&2; exit 1; }
usage() { sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; }
num() { case $2 in '' | *[!0-9]*) die "$1 needs a non-negative integer, not '$2'" ;; esac; }

while [ $# -gt 0 ]; do
    case $1 in
    --full) MODE=full; GENS=500 ;;
    --seeds) [ $# -ge 2 ] || die "--seeds needs a value"; num --seeds "$2"; SEEDS=$2; shift ;;
    --gens) [ $# -ge 2 ] || die "--gens needs a value"; num --gens "$2"; GENS=$2; MODE=custom; shift ;;
    --pop) [ $# -ge 2 ] || die "--pop needs a value"; num --pop "$2"; POP=$2; shift ;;
    --threads) [ $# -ge 2 ] || die "--threads needs a value"; num --threads "$2"; THREADS=$2; shift ;;
    --jobs) [ $# -ge 2 ] || die "--jobs needs a value"; num --jobs "$2"; JOBS=$2; shift ;;
    --scenario) [ $# -ge 2 ] || die "--scenario needs a file"; SCENARIO=$2; shift ;;
    --groups) [ $# -ge 2 ] || die "--groups needs two range tables"; GROUPS_=$2; shift ;;
    --ga) [ $# -ge 2 ] || die "--ga needs a file"; GA=$2; shift ;;
    --no-mpi) MPI=no ;;
    --processes) SHARED=no ;;
    -o) [ $# -ge 2 ] || die "-o needs a folder"; OUT=$2; shift ;;
    -h | --help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
    esac
    shift
done
[ "$JOBS" -ge 1 ] || die "--jobs must be at least 1"
[ "$SEEDS" -ge 2 ] || die "--seeds must be at least 2 (the report gives the spread over seeds)"
[ -x "$T" ] || die "$T is missing: run make first"
[ -f "$SCENARIO" ] || die "no scenario file $SCENARIO"
[ -z "$GA" ] || [ -f "$GA" ] || die "no GA parameter file $GA"
[ "$(echo $GROUPS_ | wc -w)" -eq 2 ] || die "--groups needs two range tables, not '$GROUPS_'"
for g in $GROUPS_; do [ -f "models/ranges/$g.yaml" ] || die "no range table models/ranges/$g.yaml"; done
command -v gnuplot >/dev/null || die "gnuplot is missing: run scripts/setup.sh"
command -v python3 >/dev/null || die "python3 is missing: run scripts/setup.sh"
mkdir -p "$OUT/runs" || die "cannot create $OUT"

# ---- the runs: JOBS at a time, each on THREADS threads, a new one as soon as one ends ----
# Independent runs side by side use the cores fully; threads inside one run wait for each
# other at every generation. Each run's own progress goes to its log beside its folder.
run_one() { # group seed: becomes the evolve (or resume) of one run into its folder
    dir="$OUT/runs/$1/seed$2"
    if [ -f "$dir/checkpoint.ga" ]; then
        exec "$T" evolve --resume "$dir" --gens "$GENS" --threads "$THREADS"
    fi
    rm -rf "$dir"
    exec "$T" evolve "$SCENARIO" --ranges "models/ranges/$1.yaml" ${GA:+--ga "$GA"} \
        --pop "$POP" --gens "$GENS" --seed "$2" --threads "$THREADS" -o "$dir"
}
done_already() { # group seed
    f="$OUT/runs/$1/seed$2/summary.yaml"
    [ -f "$f" ] && grep -qx "generations: $GENS" "$f" && grep -qx "population: $POP" "$f"
}
launch() { # group:seed -> a background run, added to $running as pid:group:seed
    g=${1%:*}; s=${1#*:}
    log="$OUT/runs/$g/seed$s.log"
    if [ -f "$OUT/runs/$g/seed$s/checkpoint.ga" ]; then
        echo "paper: $g seed $s: resuming to $GENS generations (log: $log)"
        run_one "$g" "$s" >>"$log" 2>&1 &
    else
        echo "paper: $g seed $s: evolving $POP x $GENS (log: $log)"
        run_one "$g" "$s" >"$log" 2>&1 &
    fi
    running="$running $!:$1"
}
# one status line of the running runs: each one's generations done (rows of its fitness.csv)
status() {
    line=""
    for r in $running; do
        r=${r#*:}; g=${r%:*}; s=${r#*:}
        rows=$(wc -l <"$OUT/runs/$g/seed$s/fitness.csv" 2>/dev/null || echo 0)
        if [ "$rows" -ge 2 ]; then gen="$((rows - 2))/$GENS"; else gen=starting; fi
        line="$line  $g s$s $gen"
    done
    echo "paper: $((($(date +%s) - start) / 60)) min, $left waiting:$line"
}
# Ctrl-C reaches the runs from the terminal; a signal sent to this script alone is passed on.
# Either way every run saves its checkpoint and stops, no new one starts, and the next call
# resumes.
stop=0; running=""
trap 'stop=130; for r in $running; do kill -INT "${r%%:*}" 2>/dev/null; done' INT TERM
start=$(date +%s)
todo=""
s=1
while [ "$s" -le "$SEEDS" ]; do
    for g in $GROUPS_; do
        mkdir -p "$OUT/runs/$g"
        if done_already "$g" "$s"; then
            echo "paper: $g seed $s: done already ($OUT/runs/$g/seed$s)"
        else
            todo="$todo $g:$s"
        fi
    done
    s=$((s + 1))
done
if [ -t 1 ]; then every=2; else every=60; fi

# ---- or: the runs as one tentou batch list: all at once on shared lanes, or one MPI job ----
write_list() { # the runs of $todo into $list, one evolve (or resume) line each, $count of them
    list="$OUT/runs/batch.list"
    count=0
    : >"$list"
    for r in $todo; do
        g=${r%:*}; s=${r#*:}; dir="$OUT/runs/$g/seed$s"
        if [ -f "$dir/checkpoint.ga" ]; then
            echo "paper: $g seed $s: resuming to $GENS generations (log: $dir.log)"
            echo "evolve --resume $dir --gens $GENS --threads $THREADS >> $dir.log" >>"$list"
        else
            echo "paper: $g seed $s: evolving $POP x $GENS (log: $dir.log)"
            rm -rf "$dir"
            echo "evolve $SCENARIO --ranges models/ranges/$g.yaml ${GA:+--ga $GA }--pop $POP" \
                "--gens $GENS --seed $s --threads $THREADS -o $dir > $dir.log" >>"$list"
        fi
        count=$((count + 1))
    done
}
run_list() { # mpi | shared: the list as one MPI job, or at once on one set of lanes
    write_list
    if [ "$1" = mpi ]; then
        ranks=$JOBS; [ "$ranks" -le "$count" ] || ranks=$count
        # Open MPI's: as root it wants these, and more ranks than cores want oversubscribing
        [ "$(id -u)" != 0 ] || export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
        export OMPI_MCA_rmaps_base_oversubscribe=1
        joblog="$OUT/runs/mpi.log"
        echo "paper: the $count runs as one MPI job: $MPIRUN -n $ranks $M batch $list" \
            "(log: $joblog)"
        $MPIRUN -n "$ranks" "$M" batch "$list" >"$joblog" 2>&1 &
        LAUNCHER=mpi
    else
        # the cores the runs would take side by side, every run's falls on all of them
        workers=$((JOBS * THREADS)); [ "$workers" -ge 1 ] || workers=1
        joblog="$OUT/runs/batch.log"
        echo "paper: the $count runs at once on $workers shared worker threads:" \
            "$T batch --shared --threads $workers $list (log: $joblog)"
        "$T" batch --shared --threads "$workers" "$list" >"$joblog" 2>&1 &
        LAUNCHER=shared
    fi
    mpid=$!
    running=""
    for r in $todo; do running="$running $mpid:$r"; done
    trap 'stop=130; kill -INT "$mpid" 2>/dev/null' INT TERM
    left=0; n=0
    while kill -0 "$mpid" 2>/dev/null; do
        sleep 1 & wait $! 2>/dev/null
        n=$((n + 1))
        if [ $((n % every)) -eq 0 ] && kill -0 "$mpid" 2>/dev/null; then
            if [ -t 1 ]; then printf '\r%s ' "$(status)"; else status; fi
        fi
    done
    wait "$mpid"
    rc=$?
    [ -t 1 ] && [ "$n" -ge "$every" ] && printf '\n'
    for r in $todo; do
        log="$OUT/runs/${r%:*}/seed${r#*:}.log"
        [ ! -f "$log" ] || tail -n 1 "$log"
    done
    if [ "$rc" -ne 0 ] && [ "$stop" -eq 0 ]; then
        stop=$rc
        tail -n 5 "$joblog" >&2
    fi
    running=""; todo=""
}
if [ "$MPI" = auto ] && [ -n "$todo" ]; then
    if command -v "${MPIRUN%% *}" >/dev/null && [ -x "$M" ]; then
        run_list mpi
    elif [ "$SHARED" = yes ]; then
        echo "paper: no MPI launcher and build ($M; make MPI=1): the runs share one set of lanes"
    else
        echo "paper: no MPI launcher and build ($M; make MPI=1): the runs go side by side"
    fi
fi
[ "$SHARED" = yes ] && [ -n "$todo" ] && run_list shared
[ "$SHARED" = no ] || [ "$LAUNCHER" = mpi ] || LAUNCHER=shared

n=0
while :; do
    # start runs while there are cores and runs to start
    set -- $todo
    while [ "$stop" -eq 0 ] && [ $# -gt 0 ] && [ "$(echo $running | wc -w)" -lt "$JOBS" ]; do
        launch "$1"
        shift
    done
    todo="$*"; left=$#
    [ -n "$running" ] || break
    sleep 1 & wait $! 2>/dev/null # a wait, so that a trapped signal is handled at once
    # collect the runs that ended
    still=""
    for r in $running; do
        if kill -0 "${r%%:*}" 2>/dev/null; then
            still="$still $r"
            continue
        fi
        wait "${r%%:*}"
        rc=$?
        [ -t 1 ] && printf '\n'
        r=${r#*:}
        tail -n 1 "$OUT/runs/${r%:*}/seed${r#*:}.log"
        if [ "$rc" -ne 0 ] && [ "$stop" -eq 0 ]; then # one failed: stop the others cleanly
            stop=$rc
            for o in $running; do kill -INT "${o%%:*}" 2>/dev/null; done
        fi
    done
    running=$still
    n=$((n + 1))
    if [ -n "$running" ] && [ $((n % every)) -eq 0 ]; then
        if [ -t 1 ]; then printf '\r%s ' "$(status)"; else status; fi
    fi
done
[ -t 1 ] && [ "$n" -ge "$every" ] && printf '\n'
[ "$stop" -eq 0 ] || { echo "paper: stopped (exit $stop); run again to resume" >&2; exit "$stop"; }
elapsed=$(($(date +%s) - start))
rjobs=$JOBS; [ "$LAUNCHER" != shared ] || rjobs=$((JOBS * THREADS)) # shared: its workers

# ---- numbers, figure data, report ----
python3 scripts/paper_report.py --out "$OUT" --mode "$MODE" --seeds "$SEEDS" --gens "$GENS" \
    --pop "$POP" --scenario "$SCENARIO" --groups $GROUPS_ --elapsed "$elapsed" --jobs "$rjobs" \
    --launcher "$LAUNCHER" || die "the report failed"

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
