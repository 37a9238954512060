#!/bin/sh
# Offscreen rendering speed of tentou-view, PNG encoding and writing included: one row per size,
# "viewer_offscreen_WxH  FPS frames/s  (N frames)". Uses the built-in demo fall at 100 frames/s.
B=${B:-build}
V=$B/bin/tentou-view
[ -x "$V" ] || { echo "viewer_fps: $V was not built"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || exit 1
for size in 640x480 1280x720; do
    rm -rf "$T/f"
    t0=$(date +%s.%N)
    "$V" --offscreen "$T/demo.csv" -o "$T/f" --size $size --fps 100 >/dev/null || exit 1
    t1=$(date +%s.%N)
    n=$(ls "$T/f" | wc -l)
    awk -v n="$n" -v a="$t0" -v b="$t1" -v s="$size" \
        'BEGIN { printf "viewer_offscreen_%-9s %8.1f frames/s  (%d frames, PNG included)\n", s, n / (b - a), n }'
done
