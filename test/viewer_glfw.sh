#!/bin/sh
# The GLFW window back end under a virtual X server renders the same pixels as OSMesa: both run
# Mesa's llvmpipe with the same buffers, so the OSMesa golden must match exactly. Then the
# interactive window runs a few frames and closes cleanly.
B=${B:-build}
V=$B/bin/tentou-view
G=test/golden
[ -x "$V" ] || { echo "viewer_glfw: $V was not built"; exit 77; }
command -v xvfb-run >/dev/null 2>&1 || { echo "viewer_glfw: xvfb-run is not installed"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
# the GL driver GLX loads is unloaded before exit, so LeakSanitizer cannot tell its blocks from
# ours (they show as "unknown module"): leak checking is off here, on in the OSMesa tests
export LSAN_OPTIONS=${LSAN_OPTIONS:-detect_leaks=0}
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || exit 1
# the only reason to skip is no display server at all: Xvfb itself would not start. Any other
# failure (a GLFW error, no GLX visual) is the window back end's, and fails the test.
if ! xvfb-run -a -s "-screen 0 1024x768x24" true >"$T/xvfb.log" 2>&1; then
    echo "viewer_glfw: Xvfb does not start, so there is no display server:"; cat "$T/xvfb.log"; exit 77
fi
if ! xvfb-run -a -s "-screen 0 1024x768x24" "$V" "$T/demo.csv" --snapshot "$T/probe.png" \
        --size 32x32 --backend glfw >"$T/probe.log" 2>&1; then
    echo "viewer_glfw: the GLFW back end failed under Xvfb:"; cat "$T/probe.log"; exit 1
fi
fail=0
for t in 0.00 0.70 1.20; do
    # one server per run: xvfb-run -a picks a free display each time
    xvfb-run -a -s "-screen 0 1024x768x24" "$V" "$T/demo.csv" --backend glfw \
        --check "$G/demo_fall_t$t.png" --time $t || { echo "GLFW differs from OSMesa at t=$t"; fail=1; }
done
cp "$G/demo_fall_t0.70.png" "$T/g.png"
# the window back end's pixels through the same check code: a snapshot from each must be equal
xvfb-run -a -s "-screen 0 1024x768x24" "$V" "$T/demo.csv" --backend glfw --snapshot "$T/w.png" \
    --time 0.5 --size 200x150 >/dev/null || fail=1
"$V" "$T/demo.csv" --snapshot "$T/o.png" --time 0.5 --size 200x150 >/dev/null || fail=1
cmp -s "$T/w.png" "$T/o.png" || { echo "GLFW and OSMesa snapshots differ at 200x150"; fail=1; }
# the interactive window: 20 frames, then it closes itself
xvfb-run -a -s "-screen 0 1024x768x24" "$V" "$T/demo.csv" --frames 20 --size 320x240 ||
    { echo "the window mode failed"; fail=1; }
exit $fail
