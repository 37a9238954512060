#!/bin/sh
# Same bits whatever the build: the library is built in a temporary folder with the default
# flags, with CFLAGS=-O2, with CFLAGS="-O3 -march=native" and with clang, and the driver
# test/same_bits.c run on each: the SIMD lanes must agree with the one-by-one path genome by
# genome, every build must print the same damages to the last bit, and the short evolution
# must give test/ref/evolve-elderly-fitness.csv (the reference tentou evolve --pop 8 --gens 3
# --seed 7 produces, test/reference_outputs.sh). Costs about a minute on 2 cores.
# Under SAN=1 it checks the sanitized build in $B against the same reference instead.
set -u
B=${B:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
tail -n +2 test/ref/evolve-elderly-fitness.csv > "$tmp/ref.csv"

# run NAME CC FLAGS LIB: the driver linked against LIB, its output into $tmp/NAME.out
run() {
    name=$1 cc=$2 flags=$3 lib=$4
    # shellcheck disable=SC2086
    $cc -std=c99 -Iinclude $flags -o "$tmp/$name.bin" test/same_bits.c "$lib" \
        $(pkg-config --libs yaml-0.1 2>/dev/null || echo -lyaml) \
        $(pkg-config --libs expat 2>/dev/null || echo -lexpat) -lpthread -lm ||
        fail "$name: the driver did not build"
    "$tmp/$name.bin" . > "$tmp/$name.out" || fail "$name: the driver failed (exit $?)"
    grep -v '^D ' "$tmp/$name.out" > "$tmp/$name.csv"
    cmp -s "$tmp/$name.csv" "$tmp/ref.csv" || {
        diff "$tmp/$name.csv" "$tmp/ref.csv" | head -10
        fail "$name: the evolution differs from test/ref/evolve-elderly-fitness.csv"
    }
    if [ -f "$tmp/first.out" ]; then
        cmp -s "$tmp/first.out" "$tmp/$name.out" || {
            diff "$tmp/first.out" "$tmp/$name.out" | head -10
            fail "$name: the damages differ from those of the first build"
        }
    else
        cp "$tmp/$name.out" "$tmp/first.out"
    fi
    echo "  $name: lanes = one by one, $(grep -c '^D ' "$tmp/$name.out") damages and the evolution as the reference"
}

if [ "${SAN:-0}" = 1 ]; then
    [ -f "$B/lib/libtentou.a" ] || fail "no $B/lib/libtentou.a (make SAN=1 first)"
    run san cc "-fsanitize=address,undefined" "$B/lib/libtentou.a"
    exit 0
fi

command -v clang > /dev/null 2>&1 || fail "no clang (scripts/setup.sh installs it)"
# build NAME CC CFLAGS: only the library, in its own folder, two jobs
build() {
    nice -n 10 make -s -j2 B="$tmp/$1" CC="$2" CFLAGS="$3" "$tmp/$1/lib/libtentou.a" \
        > "$tmp/$1.log" 2>&1 || { tail -20 "$tmp/$1.log"; fail "$1: the library did not build"; }
    run "$1" "$2" "$3" "$tmp/$1/lib/libtentou.a"
}
build default cc "-O3 -g"
build O2 cc "-O2"
build native cc "-O3 -march=native"
build clang clang "-O3 -g"
echo "same bits from the default, -O2, -O3 -march=native and clang builds"
