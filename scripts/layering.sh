#!/bin/sh
# The library's layering, checked from its includes (run by `make`; test/layering.sh plants a
# violation to show that it fails). lib/ has one folder per layer, lowest first:
#   base    errors and atomic file output
#   engine  spatial algebra, the model, kinematics, dynamics, forces, contact, integrators
#   sim     scenario preparation, stance, episodes, damage, report, scene
#   evolve  the generic GA, its checkpoint, the worker pool, random streams, the fitness
#   io      the YAML loaders (the only users of libyaml), trajectory, BVH, URDF (xml.c: the
#           only user of expat), MJCF
#   study   studies: a design of many falls, each prepared, run, labelled and written
# A file includes headers of its own folder by name and of a lower folder as "layer/name.h";
# it never includes a higher folder. Nothing in lib/ or include/ includes GL, windowing, image
# or socket headers, nor tools/, viewer/ or bridge/.
# usage: scripts/layering.sh [ROOT]   (ROOT holds lib/ and include/; default: the current folder)
set -eu
root=${1:-.}
layers="base engine sim evolve io study"

rank() {
    i=0
    for l in $layers; do
        [ "$l" = "$1" ] && { echo $i; return; }
        i=$((i + 1))
    done
    echo -1
}

bad=$(
    for dir in "$root"/lib/*/; do
        layer=$(basename "$dir")
        r=$(rank "$layer")
        if [ "$r" -lt 0 ]; then echo "lib/$layer is not a layer (the layers: $layers)"; continue; fi
        for f in "$dir"*.c "$dir"*.h; do
            [ -f "$f" ] || continue
            grep -on '^ *# *include *"[a-z_]*/' "$f" | sed 's@:.*"@ @; s@/$@@' |
            while read -r line to; do
                [ "$to" = tentou ] && continue
                t=$(rank "$to")
                if [ "$t" -lt 0 ] || [ "$t" -gt "$r" ]; then
                    echo "lib/$layer/$(basename "$f"):$line: includes $to/, a layer above $layer"
                fi
            done
        done
    done
)
[ -z "$bad" ] || { printf 'layering: %s\n' "$bad" >&2; exit 1; }

bad=$(grep -lE '#include *[<"](GL/|GLFW/|EGL/|png\.h|sys/socket\.h|netinet/|\.\./(tools|viewer|bridge)/)' \
          "$root"/lib/*/*.[ch] "$root"/include/*.h "$root"/include/tentou/*.h 2>/dev/null |
      grep -v 'include/tentou/bridge\.h$' || true)
[ -z "$bad" ] || { echo "layering: forbidden include (GL, PNG, sockets or a program) in: $bad" >&2; exit 1; }

bad=$(grep -l 'yaml\.h' "$root"/lib/*/*.[ch] "$root"/include/*.h "$root"/include/tentou/*.h 2>/dev/null |
      grep -v '/lib/io/loader[a-z_]*\.[ch]$' || true)
[ -z "$bad" ] || { echo "layering: only lib/io/loader*.c may include yaml.h: $bad" >&2; exit 1; }

bad=$(grep -lE '#include *[<"](expat|libxml/)' "$root"/lib/*/*.[ch] "$root"/include/*.h \
          "$root"/include/tentou/*.h 2>/dev/null | grep -v '/lib/io/xml\.c$' || true)
[ -z "$bad" ] || { echo "layering: only lib/io/xml.c may include expat.h: $bad" >&2; exit 1; }
exit 0
