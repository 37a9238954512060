#!/bin/sh
# The golden check's tolerance against a real second renderer: Mesa's softpipe rounds shaded
# colours one step apart from llvmpipe and moves edge pixels, so the goldens (drawn by llvmpipe)
# must pass within the tolerance through both offscreen back ends (the demo's boxes, and the
# spheres and capsules of test/data/viewer/round-fall.csv), and a wrong frame must still fail.
# About 4 s.
B=${B:-build}
V=$B/bin/tentou-view
G=test/golden
[ -x "$V" ] || { echo "viewer_softpipe: $V was not built"; exit 1; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}
export GALLIUM_DRIVER=softpipe
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || exit 1
fail=0
for be in default egl; do
    opt=""
    # Mesa's EGL driver is unloaded before exit: LeakSanitizer would see its blocks as an
    # unknown module's, so leak checking is off for the EGL runs (on for OSMesa)
    [ $be = egl ] && opt="--backend egl" && export LSAN_OPTIONS=detect_leaks=0
    for t in 0.00 0.70 1.20; do
        cp "$G/demo_fall_t$t.png" "$T/g.png"
        if "$V" "$T/demo.csv" --check "$T/g.png" --time $t $opt >"$T/log" 2>&1 &&
            grep -q "other renderer" "$T/log" && ! grep -q " 0 of" "$T/log"; then
            echo "ok   $be t=$t: $(cat "$T/log")"
        else
            echo "FAIL $be t=$t: softpipe is not within the tolerance (or not used):"; cat "$T/log"; fail=1
        fi
    done
    # the spheres and capsules of the round-limbed fall: smooth shading, within it too
    for c in "0.60 round_fall_t0.60" "1.30 round_fall_t1.30_peaks --peaks"; do
        set -- $c
        cp "$G/$2.png" "$T/g.png"
        t=$1
        shift 2
        if "$V" test/data/viewer/round-fall.csv --check "$T/g.png" --time $t $opt "$@" >"$T/log" 2>&1 &&
            grep -q "other renderer" "$T/log" && ! grep -q " 0 of" "$T/log"; then
            echo "ok   $be round t=$t: $(cat "$T/log")"
        else
            echo "FAIL $be round t=$t: softpipe is not within the tolerance (or not used):"; cat "$T/log"; fail=1
        fi
    done
    # the t=0.70 golden against the t=1.20 frame: far past the tolerance
    cp "$G/demo_fall_t0.70.png" "$T/wrong.png"
    if "$V" "$T/demo.csv" --check "$T/wrong.png" --time 1.2 $opt >"$T/log" 2>&1; then
        echo "FAIL $be: the check passed a wrong frame on softpipe"; cat "$T/log"; fail=1
    elif grep -q "softpipe" "$T/log"; then
        echo "ok   $be: a wrong frame fails: $(head -n 1 "$T/log")"
    else
        echo "FAIL $be: no softpipe report"; cat "$T/log"; fail=1
    fi
done
exit $fail
