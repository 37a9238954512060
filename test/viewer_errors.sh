#!/bin/sh
# Bad input to tentou-view: each case must exit non-zero with a clear message, never crash.
B=${B:-build}
V=$B/bin/tentou-view
[ -x "$V" ] || { echo "viewer_errors: $V was not built"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || exit 1
fail=0

# expect NAME PATTERN COMMAND...: non-zero exit (not a signal) and PATTERN on stderr
expect() {
    name=$1; pat=$2; shift 2
    "$@" >"$T/out" 2>"$T/err"; rc=$?
    if [ $rc -eq 0 ] || [ $rc -gt 125 ]; then
        echo "FAIL $name: exit $rc"; cat "$T/err"; fail=1
    elif ! grep -q -e "$pat" "$T/err"; then
        echo "FAIL $name: no '$pat' in:"; cat "$T/err"; fail=1
    else
        echo "ok   $name: $(head -n 1 "$T/err")"
    fi
}

expect "missing file" "nope.csv: error: cannot open the trajectory: No such file or directory" "$V" --offscreen "$T/nope.csv" -o "$T/frames"
# the command line: each mistake named as what it is, with the --help hint
expect "unknown option" "tentou-view: error: unknown option '--foo'" "$V" "$T/demo.csv" --foo bar
expect "help hint" "(see 'tentou-view --help')" "$V" "$T/demo.csv" --foo
expect "missing value" "option --time needs a value" "$V" "$T/demo.csv" --snapshot "$T/s.png" --time
expect "value out of range" "--elevation: '95' is not a number in \[-10, 89\]" "$V" "$T/demo.csv" --elevation 95
expect "two trajectories" "unexpected argument" "$V" "$T/demo.csv" "$T/demo.csv"
# the floor: a scenario that is not there or not right is named, numbers out of range refused
expect "floor scenario missing" "nope.yaml" "$V" "$T/demo.csv" --snapshot "$T/s.png" --scenario "$T/nope.yaml"
printf 'body: %s/models/humanoid.yaml\nfloor: {stiffness: 5e4}\n' "$(pwd)" >"$T/badscen.yaml"
expect "floor scenario bad" "badscen.yaml:1:1: error: missing key" "$V" "$T/demo.csv" --snapshot "$T/s.png" --scenario "$T/badscen.yaml"
expect "floor stiffness range" "--floor-stiffness: '0' is not a number in \[1, 1e+07\]" "$V" "$T/demo.csv" --snapshot "$T/s.png" --floor-stiffness 0
expect "floor damping range" "--floor-damping: '-1'" "$V" "$T/demo.csv" --snapshot "$T/s.png" --floor-damping -1
[ ! -e "$T/s.png" ] || { echo "FAIL a refused floor left a snapshot"; fail=1; }
"$V" --version | grep -qx "tentou-view [0-9][0-9.]*" || { echo "FAIL --version: $("$V" --version)"; fail=1; }
printf 'time,a,b\n0,1,2\n' >"$T/plain.csv"
expect "not a trajectory" "not a tentou trajectory" "$V" --offscreen "$T/plain.csv" -o "$T/f"
sed '/^time,/s/r_knee_y/r_knee_q/' "$T/demo.csv" >"$T/renamed.csv"
expect "unknown column" "does not match" "$V" --offscreen "$T/renamed.csv" -o "$T/f"
# a body without the column: drop r_knee_y everywhere
awk -F, '/^#/{print;next} !k{for(i=1;i<=NF;i++)if($i=="r_knee_y")k=i}
    {s="";for(i=1;i<=NF;i++)if(i!=k)s=s (s==""?"":",") $i;print s}' "$T/demo.csv" >"$T/dropped.csv"
expect "missing DOF column" "expects 'r_knee_y'" "$V" --offscreen "$T/dropped.csv" -o "$T/f"
# link positions recorded from another body: the pelvis 10 cm off in frame 1
awk -F, 'BEGIN{OFS=","} /^#/{print;next} !k{for(i=1;i<=NF;i++)if($i=="pelvis_x")k=i}
    n++==1{$k=$k+0.1} {print}' "$T/demo.csv" >"$T/moved.csv"
expect "other body's links" "does not match the model" "$V" --offscreen "$T/moved.csv" -o "$T/f"
row=$(($(grep -c '^#' "$T/demo.csv") + 6)) # a frame's row, past the comments and the header
sed "${row}s/,[^,]*\$//" "$T/demo.csv" >"$T/short.csv"
expect "short row" "fields, the header has" "$V" --offscreen "$T/short.csv" -o "$T/f"
sed "${row}s/^\([^,]*\),/\1x,/" "$T/demo.csv" >"$T/nan.csv"
expect "bad number" "expected a number" "$V" --offscreen "$T/nan.csv" -o "$T/f"
expect "endless input" "line longer than" "$V" --offscreen /dev/zero -o "$T/f"
truncate -s 300M "$T/huge.csv" # sparse: costs no disk
expect "huge file" "larger than" "$V" --offscreen "$T/huge.csv" -o "$T/f"
rm -f "$T/huge.csv"
sed 's|^# body: .*|# body: /nonexistent/body.yaml|' "$T/demo.csv" >"$T/nobody.csv"
expect "missing body file" "body file not found" "$V" --offscreen "$T/nobody.csv" -o "$T/f"
: >"$T/afile"
expect "output is a file" "not a directory" "$V" --offscreen "$T/demo.csv" -o "$T/afile"
mkdir "$T/ro" && chmod a-w "$T/ro"
if [ "$(id -u)" -ne 0 ]; then
    expect "unwritable dir" "not writable" "$V" --offscreen "$T/demo.csv" -o "$T/ro"
fi
expect "unwritable png" "x.png: error: cannot create a file in its folder: No such file" "$V" "$T/demo.csv" --snapshot /nonexistent/dir/x.png
expect "filmstrip without step" "needs --every" "$V" --offscreen "$T/demo.csv" --filmstrip "$T/s.png"
expect "bad size" "--size" "$V" --offscreen "$T/demo.csv" -o "$T/f" --size 10xfoo
expect "missing golden" "cannot open" "$V" "$T/demo.csv" --check "$T/none.png"
printf 'not a png' >"$T/bad.png"
expect "not a png" "not a PNG" "$V" "$T/demo.csv" --check "$T/bad.png"
expect "no display" "no display" env -u DISPLAY -u WAYLAND_DISPLAY "$V" "$T/demo.csv"
if ! command -v ffmpeg >/dev/null 2>&1; then
    expect "no ffmpeg" "needs ffmpeg" "$V" --offscreen "$T/demo.csv" --video "$T/v.mp4"
fi
expect "bad video type" "mp4 or .gif" "$V" --offscreen "$T/demo.csv" --video "$T/v.avi"
ls "$T" | grep -q '\.tmp' && { echo "FAIL a temp file was left behind"; ls "$T"; fail=1; }
[ -e /nonexistent/dir/x.png ] && fail=1
exit $fail
