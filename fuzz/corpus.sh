#!/bin/sh
# Lays out the seed corpus of every fuzz target under OUT/NAME, from the project's own files:
#   sh fuzz/corpus.sh BIN OUT      (BIN: the folder of the built targets)
# The YAML targets take models/ and test/data/, the Collada one test/data/mesh/, the URDF one
# test/data/urdf/, the study one models/studies/ and test/data/study/; the others
# fuzz/seeds/NAME (hand-made sessions, requests and frames, the first rows of a fall's
# trajectory); the JSON target one message a file from the rosbridge sessions; the checkpoint seed is written by its own target
# (TN_FUZZ_SEED), as only a GA of the target's problem makes a checkpoint it accepts.
set -eu
BIN=$1
OUT=$2
rm -rf "$OUT"
mkdir -p "$OUT"
for n in body ranges scenario keyframe ga_settings trajectory checkpoint json ws http rosbridge server collada study urdf; do
    mkdir -p "$OUT/$n"
done
for f in models/humanoid.yaml test/data/*.yaml; do
    case $f in *ranges*) cp "$f" "$OUT/ranges/" ;; *) cp "$f" "$OUT/body/" ;; esac
done
cp models/ranges/*.yaml "$OUT/ranges/"
cp test/data/mesh/*.dae "$OUT/collada/"
cp test/data/urdf/*.urdf "$OUT/urdf/"
cp models/studies/*.yaml "$OUT/study/"
for f in test/data/study/*.yaml; do # their paths from test/data/study/ to models/, made ../
    sed 's|\.\./\.\./\.\./models/|../|g' "$f" >"$OUT/study/$(basename "$f")"
done
cp models/scenarios/*.yaml "$OUT/scenario/"
for f in test/data/scenario/*.yaml; do
    case $f in */keyframe-*) cp "$f" "$OUT/keyframe/" ;; *) cp "$f" "$OUT/scenario/" ;; esac
done
for n in ga_settings trajectory ws http rosbridge server collada; do
    cp fuzz/seeds/$n/* "$OUT/$n/"
done
i=0
for f in fuzz/seeds/rosbridge/*; do
    while IFS= read -r line || [ -n "$line" ]; do
        i=$((i + 1))
        printf '%s' "$line" >"$OUT/json/message$i.json"
    done <"$f"
done
mkdir -p "$OUT/.empty"
TN_FUZZ_SEED="$OUT/checkpoint/seed.ckpt" "$BIN/fuzz_checkpoint" -runs=0 "$OUT/.empty" >/dev/null 2>&1
rmdir "$OUT/.empty"
[ -s "$OUT/checkpoint/seed.ckpt" ] || { echo "fuzz/corpus.sh: no checkpoint seed written"; exit 1; }
