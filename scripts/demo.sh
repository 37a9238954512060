#!/bin/sh
# The paper's push for both age groups, once each: trajectories, damage reports, BVH files and
# filmstrips in out/demo/ (or the folder given). Run by `make demo`.
set -eu
cd "$(dirname "$0")/.."
out=${1:-out/demo}
mkdir -p "$out"
for group in elderly-65-85 adult-30-50; do
    dir="$out/$group"
    build/bin/tentou fall models/scenarios/paper-push.yaml --ranges "models/ranges/$group.yaml" -o "$dir" --force
    build/bin/tentou bvh "$dir/trajectory.csv" --model models/humanoid.yaml -o "$dir/fall.bvh"
    if [ -x build/bin/tentou-view ]; then
        GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} build/bin/tentou-view --offscreen \
            "$dir/trajectory.csv" --model models/humanoid.yaml --filmstrip "$dir/filmstrip.png" --every 250 \
            || echo "demo: no filmstrip for $group (the offscreen renderer failed)"
    fi
done
echo "demo: results in $out/ (trajectory.csv, report.yaml, fall.bvh, filmstrip.png per group)"
