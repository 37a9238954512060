#!/bin/sh
# URDF import against Pinocchio on real humanoids from the example-robot-data package
# (scripts/setup.sh installs it): PAL's Talos (talos_reduced: 32 revolute joints, 27 fixed
# ones merged, STL meshes, rotated joint frames), the simple humanoid, the ISB human model, and
# two robots with joint axes tilted in the root's frame: Unitree's G1 (29 DOFs, 18 of them
# tilted) and Aldebaran's Romeo (55 DOFs, 38 of them tilted; its 24
# massless finger and hand links get a small mass in a copy, as a singular mass matrix has no
# forward dynamics in either engine). tentou reads each file (tn_urdf_load), Pinocchio the same
# file with a free flyer; ABA, ABA with link forces, CRBA and RNEA agree to 1e-9 at 200 random
# states each (test/crosscheck_dump.c, test/crosscheck.py). Then `tentou mjcf ROBOT.urdf` says
# what it approximated, and a robot that breaks the model's rules is refused with its line.
# test/data/urdf/ok-slide.urdf adds a prismatic joint (along the root's -y, through an rpy).
# About 16 s.
set -u
B=${B:-build}
PY=${TN_PYTHON:-.venv/bin/python}
if [ ! -x "$PY" ] || ! "$PY" -c "import numpy, pinocchio" 2>/dev/null; then
    echo "skipped: $PY cannot import numpy and pinocchio (run scripts/setup.sh)"
    exit 77
fi
robots=$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix/share/example-robot-data/robots
if [ ! -d "$robots" ]; then
    echo "skipped: no example-robot-data in $PY's site-packages (run scripts/setup.sh)"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_urdf_pin.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
san=""
[ "${SAN:-0}" = 1 ] && san="-fsanitize=address,undefined -fno-omit-frame-pointer"
# shellcheck disable=SC2086
${CC:-cc} -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L -Iinclude -Itest \
    -O2 $san -o "$dir/crosscheck_dump" test/crosscheck_dump.c "$B/lib/libtentou.a" \
    $(pkg-config --libs yaml-0.1 expat 2>/dev/null || echo -lyaml -lexpat) -lpthread -lm \
    || fail "build"
# Romeo with mass on its massless links, beside a link to the package's meshes
ln -s "$robots/.." "$dir/example-robot-data" || fail "link the meshes"
sed -e 's@<mass value="0"/>@<mass value="0.01"/>@' \
    -e 's@<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>@<inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>@' \
    "$robots/romeo_description/urdf/romeo.urdf" > "$dir/romeo.urdf" || fail "romeo copy"
for urdf in talos_data/robots/talos_reduced.urdf \
            simple_humanoid_description/urdf/simple_humanoid.urdf \
            human_description/robots/human.urdf \
            g1_description/urdf/g1_29dof_rev_1_0.urdf \
            "$dir/romeo.urdf" "$(pwd)/test/data/urdf/ok-slide.urdf"; do
    name=$(basename "$urdf" .urdf)
    case $urdf in /*) path=$urdf ;; *) path=$robots/$urdf ;; esac
    "$dir/crosscheck_dump" "$dir/$name.out.urdf" 200 20261215 "$path" \
        > "$dir/$name.jsonl" || fail "$name: tentou could not read it"
    "$PY" test/crosscheck.py pinocchio "$path" "$dir/$name.jsonl" --tol 1e-9 \
        2>&1 | grep -v '^Warn' > "$dir/$name.txt"
    sed -e "s@$robots/@@" -e "s@$dir/@@" "$dir/$name.txt"
    grep -q FAIL "$dir/$name.txt" && fail "$name differs from Pinocchio"
    grep -q "aba " "$dir/$name.txt" || fail "$name: no comparison ran"
done

# the CLI says what it merged and approximated
"$B/bin/tentou" mjcf "$robots/talos_data/robots/talos_reduced.urdf" -o "$dir/talos.xml" \
    2> "$dir/err" || fail "tentou mjcf talos: $(cat "$dir/err")"
grep -q "27 fixed joints merged into their parents; 4 cylinders approximated by the capsules of the same radius and length (the cylinder capped by half spheres); 47 meshes approximated by their bounding boxes" "$dir/err" \
    || fail "the note: $(cat "$dir/err")"
# the tilted axes reach the MJCF as they are
"$B/bin/tentou" mjcf "$robots/g1_description/urdf/g1_29dof_rev_1_0.urdf" -o "$dir/g1.xml" \
    2> "$dir/err" || fail "tentou mjcf g1: $(cat "$dir/err")"
grep -q '<joint name="left_hip_roll_joint" type="hinge" axis="0.98[0-9]* 0 0.17[0-9]*"' "$dir/g1.xml" \
    || fail "g1: the tilted hip roll axis: $(grep left_hip_roll_joint "$dir/g1.xml")"
# a robot with a non-physical inertia (Romeo's small variant): refused at the line, no file
"$B/bin/tentou" mjcf "$robots/romeo_description/urdf/romeo_small.urdf" -o "$dir/rs.xml" \
    2> "$dir/err" && fail "romeo_small accepted"
grep -q "romeo_small.urdf:[0-9]*:[0-9]*: error: link 'RShoulderYawLink' has a non-physical inertia" "$dir/err" \
    || fail "romeo_small: $(cat "$dir/err")"
[ ! -e "$dir/rs.xml" ] || fail "a refused robot left a file"
echo "urdf_pinocchio: ok"
exit 0
