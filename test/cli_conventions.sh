#!/bin/sh
# What a user expects of every command: --version, --help, a mistyped command answered with
# the likely one, the commands listed in the order they are used, and one error format
# ("tentou CMD: error: ..." with the --help hint for usage errors). Under a second.
set -u
B=${B:-build}
T=$B/bin/tentou
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}

expect_error() { # status, expected text, then the command
    want_rc=$1 want=$2; shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
    [ $rc -eq "$want_rc" ] || fail "exit $rc (not $want_rc) for: $*: $(cat "$tmp/err")"
    grep -q -- "$want" "$tmp/err" || fail "for '$*' expected '$want', got: $(cat "$tmp/err")"
    echo "ok   $want"
}

version=$(sed -n 's/^#define TN_VERSION_STRING "\(.*\)"/\1/p' include/tentou.h)
[ "$($T --version)" = "tentou $version" ] || fail "tentou --version: $($T --version)"
[ "$($T version)" = "tentou $version" ] || fail "tentou version"
$T version --help | grep -q "usage: tentou version" || fail "tentou version --help"

# the commands in the order of use: simulate, optimise, export, serve, then the version
order=$($T --help | sed -n 's/^  \([a-z]*\) .*/\1/p' | tr '\n' ' ')
[ "$order" = "fall evolve sweep batch bvh urdf mjcf fmu bridge version " ] || fail "command order: $order"

expect_error 2 "tentou: error: unknown command 'fal'; did you mean 'fall'?" $T fal
expect_error 2 "did you mean 'evolve'?" $T evovle
expect_error 2 "did you mean 'bridge'?" $T bridg
expect_error 2 "did you mean 'urdf'?" $T urfd
expect_error 2 "(see 'tentou --help')" $T fal
$T frobnicate 2>&1 | grep -q "did you mean" && fail "a guess for a word like no command"
expect_error 2 "tentou: error: unknown option '--colour'" $T --colour

# every command: --help on stdout, usage errors named with the hint, system errors with why
for cmd in $order; do
    $T $cmd --help | grep -q "^usage: tentou $cmd" || fail "tentou $cmd --help"
    expect_error 2 "tentou $cmd: error: unknown option '--bogus'" $T $cmd --bogus
    grep -q "(see 'tentou $cmd --help')" "$tmp/err" || fail "tentou $cmd: no --help hint"
done
expect_error 2 "tentou bvh: error: option --fps needs a value" $T bvh x.csv -o x.bvh --fps
expect_error 2 "tentou bridge: error: --port: '70000' is not an integer in \[0, 65535\]" \
    $T bridge models/humanoid.yaml --port 70000
expect_error 2 "tentou bridge: error: option --allow-origin is given more than 16 times" \
    $T bridge models/humanoid.yaml $(i=0; while [ $i -lt 17 ]; do printf -- '--allow-origin o%d ' $i; i=$((i + 1)); done)
expect_error 1 "tentou urdf: $tmp/none.yaml: error: cannot open.*: No such file or directory" \
    $T urdf "$tmp/none.yaml"
expect_error 1 "tentou bvh: $tmp/none.csv: error: cannot open the trajectory: No such file or directory" \
    $T bvh "$tmp/none.csv" -o "$tmp/x.bvh"
$T fall models/scenarios/paper-push.yaml -o "$tmp/fall" >/dev/null || fail "fall"
expect_error 1 "tentou bvh: $tmp/no/x.bvh: error: .*: No such file or directory" \
    $T bvh "$tmp/fall/trajectory.csv" -o "$tmp/no/x.bvh"
expect_error 1 "tentou urdf: $tmp/no/x.urdf: error: .*: No such file or directory" \
    $T urdf models/humanoid.yaml -o "$tmp/no/x.urdf"
expect_error 1 "tentou mjcf: $tmp/no/x.xml: error: .*: No such file or directory" \
    $T mjcf models/humanoid.yaml -o "$tmp/no/x.xml"
[ -z "$(find "$tmp" -name "*.tmp*")" ] || fail "a temporary file was left behind"
exit 0
