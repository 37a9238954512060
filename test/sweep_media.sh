#!/bin/sh
# tentou sweep's per-fall filmstrip and video (outputs: filmstrip, video): drawn by tentou-view
# from the kept trajectory into DIR/falls/NNNNNN/filmstrip.png and fall.mp4 for the falls
# asked only; a resumed sweep draws only what is missing and leaves the rest as it was; a
# trajectory the viewer cannot read fails the sweep with the file named. About 3 s (more under
# the sanitizers). ffmpeg is optional for users; scripts/setup.sh installs it for the suite.
B=${B:-build}
T="$B/bin/tentou"
command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1 \
    || { echo "skipped: ffmpeg is not installed (scripts/setup.sh installs it)"; exit 77; }
[ -x "$B/bin/tentou-view" ] || { echo "$B/bin/tentou-view was not built"; exit 1; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-media-XXXXXX") || exit 1
trap 'rm -rf "$dir"; rm -f test/data/study/.media-$$.yaml' EXIT
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
S=test/data/study/.media-$$.yaml
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nduration: 0.3\nvariables:\n  push:\n    azimuth: [90, 180, 270]\noutputs: {files: [filmstrip, video], falls: [1, 2]}\n' >"$S"

"$T" sweep "$S" -o "$dir/a" --threads 1 >/dev/null 2>"$dir/a.err" || { cat "$dir/a.err"; exit 1; }
[ -e "$dir/a/falls/000000" ] && fail "fall 0 was not asked for but has files"
for i in 000001 000002; do
    f="$dir/a/falls/$i"
    [ -f "$f/trajectory.csv" ] || fail "fall $i has no trajectory to draw from"
    [ "$(head -c 8 "$f/filmstrip.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
        fail "fall $i: filmstrip.png is not a PNG"
    info=$(ffprobe -v error -count_frames -show_entries stream=codec_type,nb_read_frames \
           -of csv=p=0 "$f/fall.mp4") || fail "fall $i: ffprobe cannot read fall.mp4"
    frames=$(echo "$info" | sed -n 's/^video,\([0-9]*\).*/\1/p')
    [ "${frames:-0}" -ge 5 ] || fail "fall $i: fall.mp4 has ${frames:-no} frames: $info"
done

# resumed: only the missing video drawn, the filmstrip left as it was
cp "$dir/a/falls/000001/filmstrip.png" "$dir/strip-before.png"
touch -d '2000-01-01' "$dir/a/falls/000001/filmstrip.png"
rm "$dir/a/falls/000002/fall.mp4"
"$T" sweep "$S" -o "$dir/a" --resume >/dev/null 2>"$dir/b.err" || { cat "$dir/b.err"; fail "the resume failed"; }
grep -q "drew 1 filmstrip and video files" "$dir/b.err" || { cat "$dir/b.err"; fail "the resume did not draw exactly the missing video"; }
[ -f "$dir/a/falls/000002/fall.mp4" ] || fail "the missing video was not drawn again"
[ "$(find "$dir/a/falls/000001/filmstrip.png" -newer "$dir/strip-before.png")" ] &&
    fail "the resume redrew a filmstrip it had"
cmp -s "$dir/strip-before.png" "$dir/a/falls/000001/filmstrip.png" || fail "the kept filmstrip changed"

# a trajectory the viewer cannot read: the sweep fails and names the file
rm "$dir/a/falls/000002/filmstrip.png"
echo "not a trajectory" >"$dir/a/falls/000002/trajectory.csv"
"$T" sweep "$S" -o "$dir/a" --resume >/dev/null 2>"$dir/c.err" && fail "a broken trajectory was drawn"
grep -q "000002/filmstrip.png: error: tentou-view could not draw it" "$dir/c.err" ||
    { cat "$dir/c.err"; fail "no reason for the broken trajectory"; }
ls "$dir/a/falls/000002" | grep -q '\.tmp' && fail "a temporary was left"

[ "$fails" -eq 0 ] || exit 1
echo "sweep media: filmstrips and videos per fall, resumed, errors named"
