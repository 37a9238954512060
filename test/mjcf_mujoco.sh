#!/bin/sh
# `tentou mjcf` against MuJoCo (.venv, scripts/setup.sh):
# - the paper scenario's MJCF: MuJoCo's accelerations equal tentou's to 1e-9 at 200 random
#   states without contact, with and without the joint damping and the reflex actuators
#   (test/crosscheck_mjcf.c dumps tentou's side, test/crosscheck_mjcf.py compares);
# - the body alone at the zero pose in the air has no contact at all (no link-link pairs);
# - the paper's push in MuJoCo from the stance keyframe (scripts/mujoco_push.py) puts the
#   pelvis, then the head on the floor at tentou's times (test/ref's report) within 10 ms (they
#   agree to 1 ms: until the first impact both simulate the same equations);
# - bad use: no -o, a scenario of another body, a missing body: non-zero exit, no file.
# About 4 s (2 s of it MuJoCo's push in a Python loop).
set -u
B=${B:-build}
T=$B/bin/tentou
PY=${TN_PYTHON:-.venv/bin/python}
if [ ! -x "$PY" ] || ! "$PY" -c "import numpy, mujoco" 2>/dev/null; then
    echo "skipped: $PY cannot import numpy and mujoco (run scripts/setup.sh)"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_mjcf.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
san=""
[ "${SAN:-0}" = 1 ] && san="-fsanitize=address,undefined -fno-omit-frame-pointer"
# shellcheck disable=SC2086
${CC:-cc} -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L -Iinclude -Itest \
    -O2 $san -o "$dir/crosscheck_mjcf" test/crosscheck_mjcf.c "$B/lib/libtentou.a" \
    $(pkg-config --libs yaml-0.1 expat 2>/dev/null || echo -lyaml -lexpat) -lpthread -lm || fail "build"
sc=models/scenarios/paper-push.yaml
"$dir/crosscheck_mjcf" $sc "$dir/paper.xml" 200 20261215 > "$dir/paper.jsonl" || fail "dump"
"$PY" test/crosscheck_mjcf.py "$dir/paper.xml" "$dir/paper.jsonl" --tol 1e-9 || fail "accelerations"

# the CLI writes the same file as the library, and the body alone loads without contacts
"$T" mjcf models/humanoid.yaml --scenario $sc -o "$dir/cli.xml" || fail "tentou mjcf --scenario"
cmp -s "$dir/cli.xml" "$dir/paper.xml" || fail "the CLI and tn_mjcf_write differ"
"$T" mjcf models/humanoid.yaml -o "$dir/body.xml" || fail "tentou mjcf BODY"
"$PY" - "$dir/body.xml" <<'PYEOF' || fail "contacts"
import sys, mujoco
m = mujoco.MjModel.from_xml_path(sys.argv[1])
d = mujoco.MjData(m)
mujoco.mj_resetDataKeyframe(m, d, m.key("start").id)
d.qpos[2] = 2.0  # the whole body in the air: any contact would be link-link
mujoco.mj_forward(m, d)
assert m.nbody == 16 and m.njnt == 22 and m.nu == 0, (m.nbody, m.njnt, m.nu)
assert d.ncon == 0, "%d contacts in the air" % d.ncon
d.qpos[2] = 0.05  # dropped onto the floor: every contact has the floor on one side
mujoco.mj_forward(m, d)
floor = m.geom("floor").id
assert d.ncon > 0 and all(floor in (c.geom1, c.geom2) for c in d.contact[:d.ncon])
print("mjcf: no link-link contact; %d link-floor contacts when dropped" % d.ncon)
PYEOF

# the paper's push, in MuJoCo: the fall's shape agrees with tentou's (test/ref, elderly)
"$PY" scripts/mujoco_push.py "$dir/paper.xml" --body models/humanoid.yaml --duration 0.9 \
    -o "$dir/push" > /dev/null || fail "MuJoCo push"
"$PY" - "$dir/push/summary.yaml" test/ref/fall-elderly-report.yaml <<'PYEOF' || fail "push"
import sys, re
mj = dict(re.findall(r"^  (\w+): (\S+)$", open(sys.argv[1]).read(), re.M))
tn, link = {}, None
for line in open(sys.argv[2]):
    m = re.match(r"^  (\w+):$", line)
    link = m.group(1) if m else link
    m = re.match(r"^    first_impact: (\S+)", line)
    if m:
        tn[link] = m.group(1)
for name in ("pelvis", "head"):
    a, b = float(mj[name]), float(tn[name])
    print("push: %s first hits the floor at %.3f s in MuJoCo, %.3f s in tentou" % (name, a, b))
    assert abs(a - b) < 0.01, name
assert float(mj["pelvis"]) < float(mj["head"])
PYEOF

# spheres and capsules as MuJoCo's own: a body choosing its geometry per link
"$T" mjcf test/data/geometry.yaml -o "$dir/shapes.xml" || fail "mjcf of geometry.yaml"
"$PY" - "$dir/shapes.xml" <<'PYEOF' || fail "shapes"
import sys, mujoco, numpy as np
m = mujoco.MjModel.from_xml_path(sys.argv[1])
g = {m.geom(i).name: i for i in range(m.ngeom)}
T = mujoco.mjtGeom
assert m.geom_type[g["base"]] == T.mjGEOM_SPHERE and np.isclose(m.geom_size[g["base"]][0], 0.06)
# the capsule along the link's x: half length 0.15, radius 0.04, its axis turned onto x
assert m.geom_type[g["arm"]] == T.mjGEOM_CAPSULE
assert np.allclose(m.geom_size[g["arm"]][:2], [0.04, 0.15])
R = np.zeros(9); mujoco.mju_quat2Mat(R, m.geom_quat[g["arm"]])
assert np.allclose(abs(R.reshape(3, 3)[:, 2]), [1, 0, 0]), R
assert m.geom_type[g["hand"]] == T.mjGEOM_BOX and np.allclose(m.geom_size[g["hand"]], [0.01, 0.02, 0.03])
print("shapes: a sphere, a capsule and boxes as MuJoCo geoms")
PYEOF

# bad use leaves no file
"$T" mjcf models/humanoid.yaml 2> "$dir/err" && fail "no -o accepted"
grep -q "needs an output file" "$dir/err" || fail "no -o: $(cat "$dir/err")"
"$T" mjcf test/data/bad-root-parent.yaml -o "$dir/bad.xml" 2> "$dir/err" && fail "bad body accepted"
grep -q "bad-root-parent.yaml:[0-9]*:[0-9]*: error" "$dir/err" || fail "bad body: $(cat "$dir/err")"
"$T" mjcf models/ranges/elderly-65-85.yaml --scenario $sc -o "$dir/bad.xml" 2> "$dir/err" \
    && fail "another body accepted"
grep -q "the scenario's body is" "$dir/err" || fail "other body: $(cat "$dir/err")"
[ ! -e "$dir/bad.xml" ] || fail "a failed run left its output"
ls "$dir" | grep -q tmp && fail "a temporary file was left"
echo "mjcf_mujoco: ok"
exit 0
