#!/bin/sh
# URDF import against Pinocchio on real humanoids from the example-robot-data package
# (scripts/setup.sh installs it): PAL's Talos (talos_reduced: 32 revolute joints, 27 fixed
# ones merged, STL meshes, rotated joint frames), the simple humanoid, the ISB human model, and
# two robots with joint axes tilted in the root's frame: Unitree's G1 (29 DOFs, 18 of them
# tilted) and Aldebaran's Romeo (55 DOFs, 38 of them tilted). tentou reads each file
# (tn_urdf_load), Pinocchio the same file with a free flyer; ABA, ABA with link forces, CRBA
# and RNEA agree to 1e-9 at 200 random states each (test/crosscheck_dump.c,
# test/crosscheck.py). Romeo as shipped has 24 massless hand links: refused (a singular mass
# matrix), then imported with `tentou urdf --bound-mass --bound-inertia`, its bounded export
# read by tentou and the shipped file by Pinocchio with the same bounds. Then `tentou mjcf
# ROBOT.urdf` says what it approximated, and a robot that breaks the model's rules is refused
# with its line.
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
# tentou reads FILE, Pinocchio PIN_FILE (with ARGS: the bounds); they must agree
compare() {
    name=$1 file=$2 pin_file=$3
    shift 3
    "$dir/crosscheck_dump" "$dir/$name.out.urdf" 200 20261215 "$file" \
        > "$dir/$name.jsonl" || fail "$name: tentou could not read it"
    "$PY" test/crosscheck.py pinocchio "$pin_file" "$dir/$name.jsonl" --tol 1e-9 "$@" \
        2>&1 | grep -v '^Warn' > "$dir/$name.txt"
    sed -e "s@$robots/@@" -e "s@$dir/@@" "$dir/$name.txt"
    grep -q FAIL "$dir/$name.txt" && fail "$name differs from Pinocchio"
    grep -q "aba " "$dir/$name.txt" || fail "$name: no comparison ran"
}
for urdf in talos_data/robots/talos_reduced.urdf \
            simple_humanoid_description/urdf/simple_humanoid.urdf \
            human_description/robots/human.urdf \
            g1_description/urdf/g1_29dof_rev_1_0.urdf; do
    compare "$(basename "$urdf" .urdf)" "$robots/$urdf" "$robots/$urdf"
done
compare ok-slide "$(pwd)/test/data/urdf/ok-slide.urdf" "$(pwd)/test/data/urdf/ok-slide.urdf"

# Romeo as shipped: its 24 massless hand links make the mass matrix singular, refused with the
# DOF named; `tentou urdf` bounds them (10 g, 1e-6 kg m^2), names them, and writes the robot
# as tentou reads it; Pinocchio reads the shipped file with the same bounds on its bodies
romeo=$robots/romeo_description/urdf/romeo.urdf
"$B/bin/tentou" urdf "$romeo" -o "$dir/romeo.urdf" 2> "$dir/err" && fail "massless Romeo accepted"
grep -q "romeo.urdf: error: link 'LFinger11Link' and every link below it have no mass or no inertia about the axis of DOF 'LHand': the mass matrix is singular; give them mass and inertia (tentou urdf --bound-mass KG --bound-inertia KGM2)" "$dir/err" \
    || fail "massless Romeo: $(cat "$dir/err")"
[ ! -e "$dir/romeo.urdf" ] || fail "a refused robot left a file"
"$B/bin/tentou" urdf "$romeo" --bound-mass 0.01 --bound-inertia 1e-6 -o "$dir/romeo.urdf" \
    2> "$dir/err" || fail "bounded Romeo: $(cat "$dir/err")"
grep -q "the mass of 24 links raised to 0.01 kg; principal inertias of 24 links raised to 1e-06 kg m^2$" "$dir/err" \
    || fail "the bounds' note: $(cat "$dir/err")"
grep -q "romeo.urdf: mass raised to 0.01 kg: LFinger11Link, LFinger12Link, .*, RThumb3Link$" "$dir/err" \
    || fail "the bounded links: $(cat "$dir/err")"
compare romeo "$dir/romeo.urdf" "$romeo" --bound-mass 0.01 --bound-inertia 1e-6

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
