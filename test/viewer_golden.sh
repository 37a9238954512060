#!/bin/sh
# tentou-view --check against the golden images in test/golden/ (OSMesa, llvmpipe): three
# moments of the built-in demo fall (160x120, boxes only), and two of a fall of a body whose head
# is a sphere and whose limbs are capsules (test/data/viewer/round-fall.csv, 240x180: shaded,
# shadowed, with the floor-force arrows, and coloured by peak force), exact when the renderer
# matches the one recorded in each golden, through the default back end and through EGL. Then
# the check itself must fail on a wrong frame and write actual + diff images. About 2 s.
# Regenerate the goldens with:  sh test/viewer_golden.sh --update
B=${B:-build}
V=$B/bin/tentou-view
G=test/golden
[ -x "$V" ] || { echo "viewer_golden: $V was not built (OSMesa/GLFW/libpng missing?)"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# Mesa keeps some allocations until exit: suppressed by library, ours are still reported
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}

if ! "$V" --demo-trajectory "$T/demo.csv" >/dev/null; then echo "cannot write the demo"; exit 1; fi
if ! "$V" "$T/demo.csv" --snapshot "$T/probe.png" --size 32x32 >"$T/probe.log" 2>&1; then
    if grep -q "OSMesa could not create" "$T/probe.log"; then
        echo "viewer_golden: OSMesa is unavailable here:"; cat "$T/probe.log"; exit 77
    fi
    echo "viewer_golden: offscreen rendering failed:"; cat "$T/probe.log"; exit 1
fi

fail=0
# golden IMAGE TRAJECTORY TIME SIZE [VIEWER OPTIONS...]: checked, or written with --update
golden() {
    g=$1 traj=$2 t=$3 size=$4
    shift 4
    if [ "$update" = 1 ]; then
        "$V" "$traj" --snapshot "$g" --time $t --size $size "$@" || fail=1
        return
    fi
    if [ ! -f "$g" ]; then echo "missing golden $g"; fail=1; return; fi
    "$V" "$traj" --check "$g" --time $t "$@" || { echo "golden mismatch: $g"; fail=1; }
    # the EGL back end on the same llvmpipe: the same pixels, exactly. Mesa's EGL driver is
    # unloaded before exit, so LeakSanitizer cannot tell its blocks from ours ("unknown
    # module"): leak checking is off for these runs, on for the OSMesa ones
    LSAN_OPTIONS=detect_leaks=0 "$V" "$traj" --check "$g" --time $t --backend egl "$@" ||
        { echo "golden mismatch through EGL: $g"; fail=1; }
}
update=0
[ "$1" = --update ] && update=1
for t in 0.00 0.70 1.20; do
    golden "$G/demo_fall_t$t.png" "$T/demo.csv" $t 160x120
done
# spheres and capsules: mid-fall with the arrows of the contacts reconstructed at the round
# geometries' lowest points, and at rest coloured by each link's peak floor force
R=test/data/viewer/round-fall.csv
golden "$G/round_fall_t0.60.png" $R 0.60 240x180
golden "$G/round_fall_t1.30_peaks.png" $R 1.30 240x180 --peaks
[ "$update" = 1 ] && exit $fail

# a check that cannot fail proves nothing: the t=0.70 golden against the t=1.20 frame
cp "$G/demo_fall_t0.70.png" "$T/wrong.png"
if "$V" "$T/demo.csv" --check "$T/wrong.png" --time 1.2 >"$T/wrong.log" 2>&1; then
    echo "the check passed a wrong frame"; cat "$T/wrong.log"; fail=1
fi
grep -q "pixels differ" "$T/wrong.log" || { echo "no difference report:"; cat "$T/wrong.log"; fail=1; }
for f in "$T/wrong.actual.png" "$T/wrong.diff.png"; do
    [ -s "$f" ] || { echo "the failed check did not write $f"; fail=1; }
done
# the actual image it wrote is the t=1.20 frame, so it passes against the t=1.20 golden
"$V" "$T/demo.csv" --check "$T/wrong.actual.png" --time 1.2 >/dev/null ||
    { echo "the written actual image is not the rendered frame"; fail=1; }
exit $fail
