#!/bin/sh
# tentou-view --video through ffmpeg: an MP4 and a GIF of the demo fall, checked with ffprobe
# for size and frame count. ffmpeg is optional for users; scripts/setup.sh installs it for the
# suite, which skips only where it is missing.
B=${B:-build}
V=$B/bin/tentou-view
command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1 \
    || { echo "skipped: ffmpeg is not installed (scripts/setup.sh installs it)"; exit 77; }
[ -x "$V" ] || { echo "$V was not built"; exit 1; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || exit 1
"$V" --offscreen "$T/demo.csv" --video "$T/fall.mp4" --size 320x240 --fps 25 >/dev/null || exit 1
info=$(ffprobe -v error -count_frames -show_entries stream=codec_type,width,height,nb_read_frames \
       -of csv=p=0 "$T/fall.mp4") || { echo "ffprobe cannot read the MP4"; exit 1; }
echo "mp4: $info"
echo "$info" | grep -q '^video,320,240,' || { echo "unexpected MP4 stream: $info"; exit 1; }
frames=$(echo "$info" | cut -d, -f4)
[ "$frames" -gt 10 ] || { echo "too few frames: $frames"; exit 1; }
"$V" --offscreen "$T/demo.csv" --video "$T/fall.gif" --size 160x120 >/dev/null || exit 1
ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$T/fall.gif" | grep -q gif \
    || { echo "not a GIF"; exit 1; }
# the video is atomic: a failing run leaves the previous file as it was, and no temporary
cp "$T/fall.gif" "$T/before.gif"
mkdir "$T/bin" && cat >"$T/bin/ffmpeg" <<'FAKE'
#!/bin/sh
# an ffmpeg that writes half a file where it is told to, then fails
for last; do :; done
cat >/dev/null; echo half >"$last"; exit 1
FAKE
chmod +x "$T/bin/ffmpeg"
PATH="$T/bin:$PATH" "$V" --offscreen "$T/demo.csv" --video "$T/fall.gif" --size 160x120 2>"$T/err" \
    && { echo "a failing ffmpeg was not noticed"; exit 1; }
grep -q "fall.gif: error: ffmpeg failed" "$T/err" || { echo "unexpected error: $(cat "$T/err")"; exit 1; }
cmp -s "$T/before.gif" "$T/fall.gif" || { echo "a failing run changed the previous video"; exit 1; }
"$V" --offscreen "$T/demo.csv" --video "$T/no/such/dir/v.mp4" 2>"$T/err" && { echo "wrote into a missing folder"; exit 1; }
grep -q "v.mp4: error: cannot create a file in its folder: No such file or directory" "$T/err" \
    || { echo "unexpected error: $(cat "$T/err")"; exit 1; }
ls "$T" | grep -q '\.tmp' && { echo "a temp file was left"; exit 1; }
exit 0
