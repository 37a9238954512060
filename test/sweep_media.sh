#!/bin/sh
# tentou sweep's per-fall filmstrip and video (outputs: filmstrip, video): drawn by tentou-view
# from the kept trajectory into DIR/falls/NNNNNN/filmstrip.png and fall.mp4 for the falls
# asked only; a resumed sweep draws only what is missing and leaves the rest as it was; a
# trajectory the viewer cannot read fails the sweep with the file named. Each fall is drawn
# with its own body (body.yaml, the study's body scaled to the fall's subject): for a 1.45 m
# and a 1.95 m subject the drawn bodies stand as high as their statures say, the pictures are
# those tentou-view draws from the trajectory alone (its header names body.yaml), another
# subject's body is refused, and a resume redraws only the missing picture. Each fall is
# drawn on its own floor too (below). About 7 s (more under the sanitizers). ffmpeg is optional for users; scripts/setup.sh installs it for the
# suite.
B=${B:-build}
T="$B/bin/tentou"
V="$B/bin/tentou-view"
command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1 \
    || { echo "skipped: ffmpeg is not installed (scripts/setup.sh installs it)"; exit 77; }
[ -x "$B/bin/tentou-view" ] || { echo "$B/bin/tentou-view was not built"; exit 1; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-media-XXXXXX") || exit 1
trap 'rm -rf "$dir"; rm -f test/data/study/.media-$$.yaml test/data/study/.media-body-$$.yaml' EXIT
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

# two subjects far apart, each drawn with the body its fall ran (test_study.c checks that
# body.yaml loads as that model to the bit)
S2=test/data/study/.media-body-$$.yaml
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nduration: 0.3\nvariables:\n  body:\n    stature: [1.45, 1.95]\noutputs: [filmstrip]\n' >"$S2"
"$T" sweep "$S2" -o "$dir/s" --threads 1 >/dev/null 2>"$dir/s.err" || { cat "$dir/s.err"; exit 1; }
for i in 0 1; do
    f="$dir/s/falls/00000$i"
    [ -f "$f/body.yaml" ] || fail "fall $i has no body.yaml"
    grep -qx "# body: body.yaml" "$f/trajectory.csv" || fail "fall $i: the trajectory does not name its body.yaml"
    # the trajectory alone (its header's body.yaml, beside it) draws the sweep's very picture
    "$V" --offscreen "$f/trajectory.csv" --filmstrip "$dir/again$i.png" --every 250 >"$dir/v$i.out" 2>&1 ||
        { cat "$dir/v$i.out"; fail "fall $i: tentou-view cannot draw the trajectory with its body"; }
    cmp -s "$dir/again$i.png" "$f/filmstrip.png" || fail "fall $i: the sweep's filmstrip is not drawn with body.yaml"
done
grep -q "body humanoid of 1.45 m" "$dir/v0.out" && grep -q "body humanoid of 1.95 m" "$dir/v1.out" ||
    fail "the viewer did not draw the fall's statures: $(cat "$dir/v0.out" "$dir/v1.out")"
h0=$(sed -n 's/.*, \([0-9.]*\) m high at .*/\1/p' "$dir/v0.out")
h1=$(sed -n 's/.*, \([0-9.]*\) m high at .*/\1/p' "$dir/v1.out")
# the drawn boxes' height in the first pose: stature less the bent knees, so in proportion
awk -v a="${h0:-0}" -v b="${h1:-0}" 'BEGIN { r = b / (a > 0 ? a : 1); exit !(a > 1.3 && a < 1.45 && r > 0.99 * 1.95 / 1.45 && r < 1.01 * 1.95 / 1.45) }' ||
    fail "drawn heights $h0 m and $h1 m do not scale as 1.45 m to 1.95 m"
cmp -s "$dir/s/falls/000000/filmstrip.png" "$dir/s/falls/000001/filmstrip.png" && fail "the two subjects' filmstrips are the same"
# another subject's body, or the study's own body file, does not fit the trajectory: refused
"$V" --offscreen "$dir/s/falls/000000/trajectory.csv" --model "$dir/s/falls/000001/body.yaml" \
    --filmstrip "$dir/x.png" --every 250 >/dev/null 2>"$dir/x.err" && fail "the 1.95 m body drew the 1.45 m fall"
grep -q "does not match the model" "$dir/x.err" || { cat "$dir/x.err"; fail "no reason for the wrong body"; }
"$V" --offscreen "$dir/s/falls/000000/trajectory.csv" --model models/humanoid.yaml \
    --filmstrip "$dir/x.png" --every 250 >/dev/null 2>&1 && fail "the 1.70 m body file drew the 1.45 m fall"
# resumed: only the missing filmstrip drawn, the kept one and both bodies as they were
cp "$dir/s/falls/000000/filmstrip.png" "$dir/s0-before.png"
cp "$dir/s/falls/000000/body.yaml" "$dir/b0-before.yaml"
touch -d '2000-01-01' "$dir/s/falls/000000/filmstrip.png" "$dir/s/falls/000000/body.yaml"
rm "$dir/s/falls/000001/filmstrip.png"
"$T" sweep "$S2" -o "$dir/s" --resume >/dev/null 2>"$dir/s2.err" || { cat "$dir/s2.err"; fail "the resume of the two subjects failed"; }
grep -q "drew 1 filmstrip and video files" "$dir/s2.err" || { cat "$dir/s2.err"; fail "the resume did not draw exactly the missing filmstrip"; }
cmp -s "$dir/again1.png" "$dir/s/falls/000001/filmstrip.png" || fail "the redrawn filmstrip differs"
[ "$(find "$dir/s/falls/000000" -newer "$dir/s0-before.png" -name '*.png' -o -newer "$dir/s0-before.png" -name body.yaml)" ] &&
    fail "the resume rewrote a finished fall's filmstrip or body"
cmp -s "$dir/b0-before.yaml" "$dir/s/falls/000000/body.yaml" || fail "the kept body changed"

# each fall drawn on its own floor: the base scenario's floor raised to 0.25 m, a soft and a
# stiff floor swept. The sweep's filmstrip is the viewer's picture of that floor (given by
# its numbers or by the scenario file), the body stands on the drawn floor, and the arrows
# (the floor forces the viewer reconstructs from the poses with the floor's stiffness and
# damping) carry the body's weight at the settled start and reach the peak the fall recorded
# (report.yaml): within 0.6-1.25 of it, the 100 Hz frames sampling a stiff floor's short
# impact low. Drawn on the default floor (at 0 m) the body hovers; at the right height with
# the default stiffness (50 kN/m) its arrows are off by the ratio of the stiffnesses.
F="$dir/raised.yaml"
sed -e "s|^body: \.\./|body: $(pwd)/models/|" -e "s|^ranges: \.\./|ranges: $(pwd)/models/|" \
    -e 's|^  height: 0.0$|  height: 0.25|' models/scenarios/paper-push.yaml >"$F"
grep -qx '  height: 0.25' "$F" || fail "the raised floor's scenario was not written"
printf 'scenario: %s\ndesign: grid\nduration: 1.0\nvariables:\n  floor:\n    stiffness: [2.5e4, 2.0e5]\noutputs: [filmstrip, report]\n' "$F" >"$dir/floor.yaml"
"$T" sweep "$dir/floor.yaml" -o "$dir/f" --threads 1 >/dev/null 2>"$dir/f.err" || { cat "$dir/f.err"; exit 1; }
weight=$(awk 'BEGIN { print 65 * 9.81 }')  # the humanoid's 65 kg
i=0
for k in 25000 200000; do
    f="$dir/f/falls/00000$i"
    floor="--floor-height 0.25 --floor-stiffness $k --floor-damping 150"
    # shellcheck disable=SC2086
    "$V" --offscreen "$f/trajectory.csv" --filmstrip "$dir/own$i.png" --every 250 $floor >"$dir/own$i.out" 2>&1 ||
        { cat "$dir/own$i.out"; fail "fall $i: the viewer cannot draw it on its floor"; }
    cmp -s "$dir/own$i.png" "$f/filmstrip.png" || fail "fall $i: the sweep's filmstrip is not drawn on the fall's floor"
    "$V" --offscreen "$f/trajectory.csv" --filmstrip "$dir/scen$i.png" --every 250 --scenario "$F" \
        --floor-stiffness $k >/dev/null 2>&1 && cmp -s "$dir/scen$i.png" "$f/filmstrip.png" ||
        fail "fall $i: the floor read from the scenario file (--scenario) is not the fall's"
    "$V" --offscreen "$f/trajectory.csv" --filmstrip "$dir/def$i.png" --every 250 >"$dir/def$i.out" 2>&1 ||
        { cat "$dir/def$i.out"; fail "fall $i: the viewer cannot draw it on the default floor"; }
    cmp -s "$dir/def$i.png" "$f/filmstrip.png" && fail "fall $i: drawn on the default floor"
    grep -q "floor at 0.2500 m, $k N/m, 150 N s/m" "$dir/own$i.out" || fail "fall $i: not drawn on its floor: $(cat "$dir/own$i.out")"
    # the body stands on the floor drawn: its lowest point a few mm into the raised floor
    low=$(sed -n 's/.*lowest at \([-0-9.]*\) m.*/\1/p' "$dir/own$i.out")
    awk -v z="${low:-9}" 'BEGIN { exit !(z > 0.24 && z < 0.25) }' || fail "fall $i: its lowest point $low m is not on the 0.25 m floor"
    # shellcheck disable=SC2086
    start=$("$V" "$f/trajectory.csv" --snapshot "$dir/t0.png" --time 0 $floor | sed -n 's/.*floor force \([0-9.]*\) N.*/\1/p')
    # the right height with the default stiffness: the depths are the fall's, the forces not
    start_def=$("$V" "$f/trajectory.csv" --snapshot "$dir/t0.png" --time 0 --floor-height 0.25 | sed -n 's/.*floor force \([0-9.]*\) N.*/\1/p')
    "$V" --offscreen "$f/trajectory.csv" --filmstrip "$dir/stiff$i.png" --every 250 --floor-height 0.25 >"$dir/stiff$i.out" 2>&1 ||
        { cat "$dir/stiff$i.out"; fail "fall $i: the viewer cannot draw it on the default stiffness"; }
    awk -v a="${start:-0}" -v w="$weight" 'BEGIN { exit !(a > 0.98 * w && a < 1.02 * w) }' ||
        fail "fall $i: the arrows at the start carry ${start:-no} N, not the weight $weight N"
    awk -v a="${start_def:-0}" -v w="$weight" 'BEGIN { exit !(a < 0.7 * w || a > 1.3 * w) }' ||
        fail "fall $i: on the default stiffness the start's arrows carry $start_def N"
    rec=$(sed -n 's/^ *peak_force: \([0-9.e+]*\).*/\1/p' "$f/report.yaml" | sort -g | tail -1)
    own=$(sed -n 's/.*peak floor force \([0-9.]*\) N.*/\1/p' "$dir/own$i.out")
    def=$(sed -n 's/.*peak floor force \([0-9.]*\) N.*/\1/p' "$dir/stiff$i.out")
    awk -v a="${own:-0}" -v r="${rec:-1}" 'BEGIN { exit !(a > 0.6 * r && a < 1.25 * r) }' ||
        fail "fall $i (k = $k N/m): the arrows' peak ${own:-?} N against the recorded peak ${rec:-?} N"
    awk -v a="${def:-0}" -v r="${rec:-1}" 'BEGIN { exit !(a < 0.6 * r || a > 1.25 * r) }' ||
        fail "fall $i (k = $k N/m): the default stiffness's arrows ($def N) fit the recorded peak $rec N"
    echo "fall $i, floor $k N/m at 0.25 m: arrows at the start $start N (weight $weight N), peak $own N (recorded $rec N); at 50 kN/m $start_def N and $def N"
    i=$((i + 1))
done
cmp -s "$dir/f/falls/000000/filmstrip.png" "$dir/f/falls/000001/filmstrip.png" && fail "the two floors' filmstrips are the same"

[ "$fails" -eq 0 ] || exit 1
echo "sweep media: filmstrips and videos per fall with the fall's own body and floor, resumed, errors named"
