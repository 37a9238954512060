#!/bin/sh
# The layering check (scripts/layering.sh) passes on the tree and fails on a planted upward
# include, a forbidden header, and a libyaml include outside the loaders.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

sh scripts/layering.sh || fail "the tree itself fails the check"
plant() { # layer/file, line to add, what the message must say
    rm -rf "$tmp/t"; mkdir -p "$tmp/t"; cp -R lib include "$tmp/t/"
    printf '%s\n' "$2" >> "$tmp/t/lib/$1"
    msg=$(sh scripts/layering.sh "$tmp/t" 2>&1) && fail "'$2' in lib/$1 passed the check"
    echo "$msg" | grep -q -- "$3" || fail "for '$2' in lib/$1 expected '$3', got: $msg"
}
plant engine/kinematics.c '#include "sim/sim.h"' 'kinematics.c:[0-9]*: includes sim/, a layer above engine'
plant sim/episode.c '#include "evolve/pool.h"' 'includes evolve/, a layer above sim'
plant base/error.c '#include "engine/spatial.h"' 'includes engine/, a layer above base'
plant engine/model.c '#include <GL/gl.h>' 'forbidden include'
plant sim/scene.c '#include <yaml.h>' 'only lib/io/loader'
echo "layering check: passes the tree, fails 5 planted violations"
