#!/bin/sh
# The test runner's strict mode (test/run.sh): on a folder of one passing and one skipping script
# test, a skip passes the run by default and fails it under TN_STRICT=1 or CI=true (not CI=false).
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$tmp/test"
cp test/run.sh "$tmp/test/"
printf 'echo "skip: planted"; exit 77\n' > "$tmp/test/a_skips.sh"
printf 'exit 0\n' > "$tmp/test/b_passes.sh"
runner() { (cd "$tmp" && env -u CI -u TN_STRICT "$@" sh test/run.sh > out 2>&1); }
runner || fail "a skip failed the default run: $(cat "$tmp/out")"
grep -q "tests: 1 passed, 0 failed, 1 skipped" "$tmp/out" || fail "default summary: $(tail -1 "$tmp/out")"
runner TN_STRICT=1 && fail "TN_STRICT=1 let a skip pass"
grep -q "failed: test/a_skips.sh(skipped)" "$tmp/out" || fail "strict run does not name the skip"
runner CI=true && fail "CI=true let a skip pass"
runner CI=false || fail "CI=false was taken as strict"
echo "run.sh: a skip passes by default, fails under TN_STRICT=1 and CI=true"
