#!/bin/sh
# Remakes the README's pictures in docs/images/: the paper's push as a filmstrip for each age
# group (five poses, 400 ms apart, with the colour key) and the DOF contact sheet.
#   sh scripts/images.sh        (after make; needs tentou-view's offscreen renderer)
set -eu
cd "$(dirname "$0")/.."
B=${B:-build}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for group in elderly:elderly-65-85 adult:adult-30-50; do
    name=${group%%:*}
    "$B/bin/tentou" fall models/scenarios/paper-push.yaml --ranges "models/ranges/${group#*:}.yaml" \
        -o "$T/$name" >/dev/null
    "$B/bin/tentou-view" --offscreen "$T/$name/trajectory.csv" --filmstrip "docs/images/fall-$name.png" \
        --every 400 --size 480x400
done
"$B/bin/tentou-view" --dof-sheet docs/images/dof-sheet.png --model models/humanoid.yaml --size 240x240
