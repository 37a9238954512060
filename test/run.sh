#!/bin/sh
# Runs every cmocka program given as an argument, then every test/*.sh script, and prints one
# closing line "N passed, N failed, N skipped". Exits non-zero when anything failed.
# TN_SCRIPTS names the script tests to run (default: every test/*.sh).
# A script test exits 0 (pass), 77 (skipped, after printing why) or anything else (fail).
# Strict mode (TN_STRICT=1, or CI set to anything but "" or "false", as CI services do): a
# skip counts as a failure, since a check that cannot run in CI is not a check.
B=${B:-build}
export B
strict=${TN_STRICT:-0}
case ${CI:-} in "" | false | 0) ;; *) strict=1 ;; esac
pass=0; fail=0; skip=0; failed=""
for t in "$@"; do
    if "$t"; then pass=$((pass + 1)); else fail=$((fail + 1)); failed="$failed $t"; fi
done
for s in ${TN_SCRIPTS:-test/*.sh}; do
    [ "$s" = test/run.sh ] && continue
    [ -f "$s" ] || continue
    echo "[ RUN      ] $s"
    sh "$s"; rc=$?
    case $rc in
    0) pass=$((pass + 1)); echo "[       OK ] $s" ;;
    77) skip=$((skip + 1)); echo "[  SKIPPED ] $s"
        [ "$strict" = 1 ] && { fail=$((fail + 1)); failed="$failed $s(skipped)"; } ;;
    *) fail=$((fail + 1)); failed="$failed $s"; echo "[  FAILED  ] $s (exit $rc)" ;;
    esac
done
[ -n "$failed" ] && echo "failed:$failed"
echo "tests: $pass passed, $fail failed, $skip skipped$([ "$strict" = 1 ] && echo " (strict: a skip fails)")"
[ "$fail" -eq 0 ]
