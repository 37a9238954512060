"""MuJoCo stepping the same body as bench_fall: the humanoid's URDF (box collision geometry),
a free root, a floor plane, RK4 at the same timestep, from tentou's settled stance, with the
paper's push applied for 0.1 s. Timed fairly: the steps run in MuJoCo's own C loop
(mujoco.rollout, one thread, the push as a per-step applied force), only the floor collides
with the body (no link-link pairs, as tentou), and the ratio is taken against tentou's bare
loop over the same first second, so both do the same work. Prints MuJoCo's median nanoseconds
per step and tentou's ratio, and writes the compiled model and the stance (fall.mjb,
fall_start.txt) for bench/mujoco_pair.sh, which times both in one process, in paired rounds.

Reads $TN_BENCH_DIR/fall.urdf and fall.txt, written by bench_fall. Prints "skipped" rows when
mujoco or numpy is missing."""
import os
import statistics
import sys
import time

REPS = 7
STEPS = 1000
PUSH_STEPS, PUSH_FORCE = 100, (-1000.0, 0.0, 0.0)  # the paper's push on the torso for 0.1 s


def save_for_pair(bench_dir, model, data, torso):
    """fall.mjb (the compiled model) and fall_start.txt (qpos at the stance, the push)"""
    import mujoco
    mjb, start = os.path.join(bench_dir, "fall.mjb"), os.path.join(bench_dir, "fall_start.txt")
    mujoco.mj_saveModel(model, mjb + ".part")
    with open(start + ".part", "w") as f:
        f.write("qpos %d %s\n" % (model.nq, " ".join("%.17g" % x for x in data.qpos)))
        f.write("push %d %d %.17g %.17g %.17g\n" % ((torso, PUSH_STEPS) + PUSH_FORCE))
    os.replace(mjb + ".part", mjb)
    os.replace(start + ".part", start)


def main():
    bench_dir = os.environ.get("TN_BENCH_DIR", "build/bench")
    urdf = os.path.join(bench_dir, "fall.urdf")
    info = os.path.join(bench_dir, "fall.txt")
    print("mujoco stepping the paper's fall on %s" % urdf)
    try:
        import mujoco
        import numpy as np
    except ImportError as e:
        print("  skipped: %s" % e)
        return 0
    if not os.path.exists(urdf) or not os.path.exists(info):
        print("  skipped: run bench_fall first (no %s)" % info)
        return 0
    values, dofs, root = {}, {}, None
    for line in open(info):
        parts = line.split()
        if parts[0] == "dof":
            dofs[parts[1]] = float(parts[2])
        elif parts[0] == "root":
            root = [float(x) for x in parts[1:]]
        else:
            values[parts[0]] = float(parts[1])

    spec = mujoco.MjSpec.from_file(urdf)
    spec.option.timestep = values["timestep"]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    body = spec.worldbody.first_body()
    body.add_freejoint()
    # the URDF's visual boxes (contype and conaffinity 0, as MuJoCo reads a <visual>) left out;
    # floor-only contacts: the collision boxes touch what has conaffinity 1, the floor alone
    spec.compiler.discardvisual = True
    for g in spec.geoms:
        if g.contype or g.conaffinity:
            g.contype, g.conaffinity = 1, 0
    floor = spec.worldbody.add_geom()
    floor.type = mujoco.mjtGeom.mjGEOM_PLANE
    floor.size = [10, 10, 0.1]
    floor.contype, floor.conaffinity = 0, 1
    model = spec.compile()
    data = mujoco.MjData(model)

    def reset():
        mujoco.mj_resetData(model, data)
        data.qpos[0:3] = root[0:3]
        data.qpos[3:7] = root[3:7]  # both w x y z
        for name, q in dofs.items():
            j = model.joint(name)
            data.qpos[model.jnt_qposadr[j.id]] = q
        mujoco.mj_forward(model, data)

    from mujoco import rollout
    torso = model.body("torso").id
    spec_full = mujoco.mjtState.mjSTATE_FULLPHYSICS
    spec_push = mujoco.mjtState.mjSTATE_XFRC_APPLIED
    reset()
    start = np.zeros(mujoco.mj_stateSize(model, spec_full))
    mujoco.mj_getState(model, data, start, spec_full)
    push = np.zeros((1, STEPS, model.nbody, 6))
    push[0, :PUSH_STEPS, torso, 0:3] = PUSH_FORCE
    push = push.reshape(1, STEPS, -1)
    # the same model, stance and push for bench/mujoco_pair.sh's paired C loops
    save_for_pair(bench_dir, model, data, torso)
    times = []
    for _ in range(REPS):
        t0 = time.perf_counter_ns()
        state, _ = rollout.rollout(model, data, start[None, :], push, control_spec=spec_push)
        times.append((time.perf_counter_ns() - t0) / STEPS)
    mujoco.mj_setState(model, data, state[0, -1], spec_full)
    mujoco.mj_forward(model, data)
    mj = statistics.median(times)
    print("  mujoco %s, nq %d nv %d, %d contacts at the end"
          % (mujoco.__version__, model.nq, model.nv, data.ncon))
    print("  MuJoCo RK4 step            %9.1f ns   (mujoco.rollout: a C loop, floor-only contacts)"
          % mj)
    # the same work: tentou's bare loop over the same first second (1000 steps) from the same
    # settled stance; the whole fall's episode figure (to rest, with its longer time on the
    # floor and the episode's damage bookkeeping) beside it
    tn, fall = values.get("loop_ns", values["step_ns"]), values["step_ns"]
    print("  tentou RK4 step, contacts  %9.1f ns   (bench_fall: the same first second, bare loop)"
          % tn)
    print("  tentou, whole fall         %9.1f ns   (bench_fall: the episode to rest)" % fall)
    print("  tentou / MuJoCo               %6.2f      (whole fall %.2f; timed minutes apart: "
          "bench/mujoco_pair.sh pairs them)" % (tn / mj, fall / mj))
    return 0


if __name__ == "__main__":
    sys.exit(main())
