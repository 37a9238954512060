#!/bin/sh
# Collada (.dae) collision meshes on real robots from the example-robot-data package
# (scripts/setup.sh installs it with Pinocchio, whose collision library coal reads meshes with
# assimp). Each collision mesh of Aldebaran's Romeo (40 files, Z up) and of iCub (28, Y up):
# tentou's bounding box (lib/io/collada.c, test/mesh_bounds.c) equals the box of the vertices
# that coal loads, to 1e-6 of the mesh's size (assimp keeps single-precision floats); coal
# leaves a Y_UP file's axes as they are, so its box is turned to Z up before the comparison.
# Then IIT's HyQ (9 Collada collision meshes) imported and checked against Pinocchio (ABA, ABA
# with link forces, CRBA, RNEA at 200 random states, 1e-9); its links' contact boxes and those
# of Kinova's arm (11 Collada meshes) equal to 1e-6 m the boxes around Pinocchio's placed
# collision geometry (test/urdf_boxes.py); and Romeo's three URDFs refused for
# what they are, not for their meshes: romeo.urdf and romeo_laas_small for their massless hand
# links, then read with bounds (tilted axes taken, romeo.urdf's 44 Collada meshes as boxes);
# romeo_small for an inertia that breaks the triangle inequality. About 5 s.
set -u
B=${B:-build}
PY=${TN_PYTHON:-.venv/bin/python}
if [ ! -x "$PY" ] || ! "$PY" -c "import numpy, pinocchio, coal" 2>/dev/null; then
    echo "skipped: $PY cannot import numpy, pinocchio and coal (run scripts/setup.sh)"
    exit 77
fi
robots=$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix/share/example-robot-data/robots
if [ ! -d "$robots/romeo_description" ]; then
    echo "skipped: no example-robot-data in $PY's site-packages (run scripts/setup.sh)"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_urdf_dae.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
san=""
[ "${SAN:-0}" = 1 ] && san="-fsanitize=address,undefined -fno-omit-frame-pointer"
libs=$(pkg-config --libs yaml-0.1 expat 2>/dev/null || echo -lyaml -lexpat)
# shellcheck disable=SC2086
for prog in mesh_bounds crosscheck_dump; do
    ${CC:-cc} -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L -Iinclude \
        -Ilib -Itest -O2 $san -o "$dir/$prog" test/$prog.c "$B/lib/libtentou.a" $libs \
        -lpthread -lm || fail "build $prog"
done

# every collision mesh of Romeo and iCub, against coal
"$dir/mesh_bounds" "$robots"/romeo_description/meshes/V1/collision/*.dae \
    "$robots"/icub_description/meshes/upmc/collision/*.dae > "$dir/boxes.txt" \
    || fail "tentou refused a mesh"
"$PY" - "$dir/boxes.txt" <<'PYEOF' || exit 1
import re, sys
import numpy as np
import coal
loader = coal.MeshLoader()
n = worst = 0
for line in open(sys.argv[1]):
    path, *box = line.split()
    lo, hi = np.array(box[:3], float), np.array(box[3:], float)
    mesh = loader.load(path, np.ones(3))
    mesh.computeLocalAABB()
    clo, chi = np.array(mesh.aabb_local.min_), np.array(mesh.aabb_local.max_)
    head = open(path, errors="replace").read(1 << 16)
    up = re.search(r"<up_axis>\s*(\w+)", head)
    if (up.group(1) if up else "Y_UP") == "Y_UP":  # (x, y, z) up Y is (x, -z, y) up Z
        clo, chi = np.array([clo[0], -chi[2], clo[1]]), np.array([chi[0], -clo[2], chi[1]])
    err = max(abs(lo - clo).max(), abs(hi - chi).max()) / max(chi - clo)
    worst = max(worst, err)
    n += 1
    if err > 1e-6:
        print("FAIL: %s: tentou %s %s, coal %s %s" % (path, lo, hi, clo, chi))
        sys.exit(1)
print("collada: %d meshes, boxes equal to coal's to %.1e of their size" % (n, worst))
PYEOF

# HyQ: its Collada collision meshes imported, its dynamics Pinocchio's
hyq=hyq_description/robots/hyq_no_sensors.urdf
"$dir/crosscheck_dump" "$dir/hyq.out.urdf" 200 20261215 "$robots/$hyq" > "$dir/hyq.jsonl" \
    || fail "hyq: tentou could not read it"
"$PY" test/crosscheck.py pinocchio "$robots/$hyq" "$dir/hyq.jsonl" --tol 1e-9 2>&1 \
    | grep -v '^Warn' > "$dir/hyq.txt"
sed "s@$robots/@@" "$dir/hyq.txt"
grep -q FAIL "$dir/hyq.txt" && fail "hyq differs from Pinocchio"
grep -q "aba " "$dir/hyq.txt" || fail "hyq: no comparison ran"
"$B/bin/tentou" mjcf "$robots/$hyq" -o "$dir/hyq.xml" 2> "$dir/err" \
    || fail "tentou mjcf hyq: $(cat "$dir/err")"
grep -q "9 meshes approximated by their bounding boxes" "$dir/err" || fail "the note: $(cat "$dir/err")"

# the links' contact boxes of HyQ and of Kinova's arm (11 Collada meshes), placed in the robot,
# against Pinocchio's collision geometry (test/urdf_boxes.py)
for urdf in $hyq kinova_description/robots/kinova.urdf; do
    "$B/bin/tentou" urdf "$robots/$urdf" -o "$dir/boxes.urdf" 2> "$dir/err" \
        || fail "tentou urdf $urdf: $(cat "$dir/err")"
    "$PY" test/urdf_boxes.py "$robots/$urdf" "$dir/boxes.urdf" "$(dirname "$(dirname "$robots")")" \
        2>&1 | grep -v '^Warn' > "$dir/boxes.txt"
    cat "$dir/boxes.txt"
    grep -q FAIL "$dir/boxes.txt" && fail "$urdf: the contact boxes differ"
    grep -q "boxes equal" "$dir/boxes.txt" || fail "$urdf: no comparison ran"
done

# Romeo: romeo.urdf and romeo_laas_small refused for their massless hand links (the DOF named),
# not for their meshes, then read with bounds on mass and inertia (the dynamics are checked in
# urdf_pinocchio.sh) and the result written as MJCF; romeo_small refused at the line at fault,
# for its inertia, not its meshes
for urdf in romeo:LFinger11Link:LHand romeo_laas_small:l_gripper:l_gripper_joint; do
    name=${urdf%%:*} link=${urdf#*:}
    dof=${link#*:} link=${link%:*}
    "$B/bin/tentou" mjcf "$robots/romeo_description/urdf/$name.urdf" -o "$dir/$name.xml" \
        2> "$dir/err" && fail "$name.urdf with massless links accepted"
    grep -q "$name.urdf: error: link '$link' and every link below it have no mass or no inertia about the axis of DOF '$dof'" "$dir/err" \
        || fail "$name.urdf: $(cat "$dir/err")"
    "$B/bin/tentou" urdf "$robots/romeo_description/urdf/$name.urdf" --bound-mass 0.01 \
        --bound-inertia 1e-6 -o "$dir/$name.urdf" 2> "$dir/err" || fail "$name.urdf: $(cat "$dir/err")"
    [ "$name" != romeo ] || grep -q "44 meshes approximated by their bounding boxes" "$dir/err" \
        || fail "romeo.urdf: $(cat "$dir/err")"
    "$B/bin/tentou" mjcf "$dir/$name.urdf" -o "$dir/$name.xml" 2> "$dir/err2" \
        || fail "$name.urdf bounded, as MJCF: $(cat "$dir/err2")"
done
"$B/bin/tentou" mjcf "$robots/romeo_description/urdf/romeo_small.urdf" -o "$dir/rs.xml" 2> "$dir/err" \
    && fail "romeo_small.urdf accepted"
grep -q "romeo_small.urdf:[0-9]*:[0-9]*: error: link 'RShoulderYawLink' has a non-physical inertia" \
    "$dir/err" || fail "romeo_small.urdf: $(cat "$dir/err")"
[ ! -e "$dir/rs.xml" ] || fail "a refused robot left a file"
echo "urdf_collada: ok"
exit 0
