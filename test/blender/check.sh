#!/bin/sh
# Blender import of a tentou BVH (scripts/blender_import.py), run by `make check-blender`
# (not by `make test`: Blender is a large install that scripts/setup.sh leaves out).
# A fall of the paper's scenario as BVH at 25 fps (neither Blender's 24 nor the usual 30), read
# by `blender -b` with the script: the import succeeds (Blender 3.4's own importer fails on
# Python 3.11 without the script's shim), the scene's rate and range are the file's, every
# link is a bone, two stills and an MP4 video are rendered headless. About 40 s on 2 cores.
set -u
B=${B:-build}
T=$B/bin/tentou
fail() { echo "FAIL: $*"; exit 1; }
command -v blender >/dev/null 2>&1 || fail "no blender on PATH (make check-blender installs it)"
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_blender.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
"$T" fall models/scenarios/paper-push.yaml -o "$dir/fall" > /dev/null || fail "tentou fall"
"$T" bvh "$dir/fall/trajectory.csv" --fps 25 -o "$dir/fall.bvh" || fail "tentou bvh"
frames=$(sed -n 's/^Frames: *//p' "$dir/fall.bvh")
blender --version | head -n 1
blender -b --python scripts/blender_import.py -- "$dir/fall.bvh" --render "$dir/stills" \
    --frames "1,$frames" --video "$dir/fall.mp4" --size 160x120 --samples 4 \
    --save "$dir/fall.blend" > "$dir/log" 2>&1 || { tail -n 20 "$dir/log"; fail "blender"; }
line=$(grep '^blender_import: ' "$dir/log") || { tail -n 20 "$dir/log"; fail "no summary line"; }
echo "$line"
echo "$line" | grep -q "fps 25 (25/1), frames 1\.\.$frames, 15 bones" || fail "scene timing or bones"
for f in "$dir/stills/frame_0001.png" "$dir/stills/frame_$(printf %04d "$frames").png"; do
    [ "$(head -c 8 "$f" | od -An -c | tr -d ' ')" = "211PNG\r\n032\n" ] || fail "not a PNG: $f"
done
video=$(ls "$dir"/fall*.mp4 2>/dev/null | head -n 1)
[ -s "$video" ] || fail "no video"
head -c 8 "$video" | tail -c 4 | grep -q ftyp || fail "not an MP4: $video"
[ -s "$dir/fall.blend" ] || fail "no .blend"
echo "check-blender: ok ($frames frames at 25 fps, stills, $(basename "$video"), .blend)"
