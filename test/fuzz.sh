#!/bin/sh
# The fuzz targets (fuzz/) in the suite, about a minute. Normal pass: `make fuzz` (clang,
# libFuzzer, ASan, UBSan) and each target fuzzed for 3 s from its seed corpus with its
# dictionary; any crash, leak, timeout or sanitizer report fails, and leaves its input in
# build-fuzz/artifacts/ (never in the project's top folder); the inputs it found are kept in
# build-fuzz/found/. SAN pass: the same targets built with the suite's compiler and sanitizers
# (`make fuzz-replay SAN=1`) replay every seed and every input found.
B=${B:-build}
MAKE=${MAKE:-make}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
dict() {
    case $1 in
    body | ranges | scenario | keyframe | ga_settings) echo fuzz/yaml.dict ;;
    trajectory) echo fuzz/csv.dict ;;
    checkpoint) echo fuzz/checkpoint.dict ;;
    collada) echo fuzz/collada.dict ;;
    study) echo fuzz/study.dict ;;
    urdf) echo fuzz/urdf.dict ;;
    json | rosbridge) echo fuzz/json.dict ;;
    http | server) echo fuzz/http.dict ;;
    *) echo fuzz/ws.dict ;;
    esac
}
names=$(ls fuzz/fuzz_*.c | sed 's|fuzz/fuzz_||; s|\.c$||')
fail=0
if [ "${SAN:-}" = 1 ]; then
    $MAKE -s --no-print-directory fuzz-replay SAN=1 >"$T/build" 2>&1 || { cat "$T/build"; exit 1; }
    for n in $names; do
        found=""
        [ -d "build-fuzz/found/$n" ] && found="build-fuzz/found/$n"
        if "$B/fuzz/fuzz_$n" "$B/fuzz/corpus/$n" $found >"$T/out" 2>&1; then
            echo "ok   $n: $(tail -n 1 "$T/out")"
        else
            echo "FAIL $n (replay under the sanitizers):"; tail -n 30 "$T/out"; fail=1
        fi
    done
    exit $fail
fi
if ! command -v "${FUZZ_CC:-clang}" >/dev/null 2>&1; then
    echo "skip: no clang for libFuzzer (scripts/setup.sh installs it)"
    exit 77
fi
$MAKE -s --no-print-directory fuzz >"$T/build" 2>&1 || { cat "$T/build"; exit 1; }
mkdir -p build-fuzz/artifacts
for n in $names; do
    rm -rf "build-fuzz/found/$n" build-fuzz/artifacts/"$n"-*
    mkdir -p "build-fuzz/found/$n"
    if build-fuzz/fuzz_$n -max_total_time=3 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -dict="$(dict "$n")" -artifact_prefix="build-fuzz/artifacts/$n-" \
        "build-fuzz/found/$n" "build-fuzz/corpus/$n" >"$T/out" 2>&1; then
        echo "ok   $n: $(grep -m 1 'stat::number_of_executed_units' "$T/out" | sed 's/.*: *//') runs, $(grep 'DONE' "$T/out" | sed 's/.*\(cov: [0-9]*\).*/\1/')"
    else
        echo "FAIL $n:"; grep -v '^#' "$T/out" | tail -n 40; fail=1
        for a in build-fuzz/artifacts/"$n"-*; do [ -f "$a" ] && echo "  its input: $a"; done
    fi
done
exit $fail
