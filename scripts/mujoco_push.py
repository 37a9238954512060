"""Steps a `tentou mjcf --scenario` file in MuJoCo from its stance keyframe with its pushes, and
writes the fall as a tentou trajectory (for tentou-view and tentou bvh) and a summary.

    python scripts/mujoco_push.py BODY.xml --body BODY.yaml [--ranges R] [--scenario S]
        [--duration 3] -o DIR

DIR/trajectory.csv has tentou's layout (include/tentou/trajectory.h): MuJoCo's qpos is tentou's
q, and the link origins are the bodies' frames. DIR/summary.yaml gives each link's first floor
contact time (s, null: never) and the head's. A push is the custom numeric pushN = [fx fy fz
start duration] applied at site pushN on every step whose start time lies in [start, start +
duration), as tentou applies it (xfrc_applied: the world force and its moment about the body's
centre of mass). The actuators hold ctrl at the keyframe's (the reflex targets).
"""
import argparse
import os
import sys

import numpy as np
import mujoco


def pushes(model):
    out = []
    for i in range(model.nnumeric):
        name = model.numeric(i).name
        if not name.startswith("push"):
            continue
        adr, n = model.numeric_adr[i], model.numeric_size[i]
        d = model.numeric_data[adr:adr + n]
        site = model.site(name)
        out.append((site.id, int(model.site_bodyid[site.id]), np.array(d[0:3]), d[3], d[4]))
    return out


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("mjcf")
    ap.add_argument("--body", required=True, help="the body file, named in the trajectory")
    ap.add_argument("--ranges", help="the range table, named in the trajectory")
    ap.add_argument("--scenario", help="the scenario, named in the trajectory")
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--rate", type=float, default=100.0, help="frames per second")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args(argv)
    model = mujoco.MjModel.from_xml_path(a.mjcf)
    data = mujoco.MjData(model)
    key = model.key("stance").id
    mujoco.mj_resetDataKeyframe(model, data, key)
    h = model.opt.timestep
    floor = model.geom("floor").id
    links = [model.body(b).name for b in range(1, model.nbody)]
    dofs = [model.joint(j).name for j in range(model.njnt)
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    first = {name: None for name in links}
    os.makedirs(a.output, exist_ok=True)
    path = os.path.join(a.output, "trajectory.csv")
    every = max(1, int(round(1.0 / (a.rate * h))))
    plist = pushes(model)
    with open(path + ".tmp", "w") as f:
        f.write("# tentou trajectory 1\n# body: %s\n" % a.body)
        for key in ("ranges", "scenario"):
            if getattr(a, key):
                f.write("# %s: %s\n" % (key, getattr(a, key)))
        cols = ["time", "root_x", "root_y", "root_z", "root_qw", "root_qx", "root_qy", "root_qz"]
        cols += dofs + ["%s_%s" % (n, c) for n in links for c in "xyz"]
        f.write(",".join(cols) + "\n")
        step, nstep = 0, int(round(a.duration / h))
        while True:
            mujoco.mj_forward(model, data)
            for c in data.contact[:data.ncon]:
                other = c.geom2 if c.geom1 == floor else c.geom1 if c.geom2 == floor else -1
                if other >= 0 and c.dist < 0:
                    name = links[model.geom_bodyid[other] - 1]
                    if first[name] is None:
                        first[name] = data.time
            if step % every == 0 or step == nstep:
                row = [data.time] + list(data.qpos) + list(data.xpos[1:].ravel())
                f.write(",".join("%.17g" % x for x in row) + "\n")
            if step == nstep:
                break
            data.xfrc_applied[:] = 0
            t = data.time
            for site, body, force, start, dur in plist:
                if start - 0.5 * h <= t < start + dur - 0.5 * h:
                    arm = data.site_xpos[site] - data.xipos[body]
                    data.xfrc_applied[body, 0:3] += force
                    data.xfrc_applied[body, 3:6] += np.cross(arm, force)
            mujoco.mj_step(model, data)
            step += 1
            if not np.all(np.isfinite(data.qpos)):
                print("mujoco_push: the simulation diverged at t = %g s" % data.time)
                return 1
    os.replace(path + ".tmp", path)
    with open(os.path.join(a.output, "summary.yaml.tmp"), "w") as f:
        f.write("# MuJoCo %s, %s from keyframe 'stance'\n" % (mujoco.__version__, a.mjcf))
        f.write("time: %.6g\nfirst_impact:            # s, first floor contact (null: never)\n"
                % data.time)
        for name in links:
            v = first[name]
            f.write("  %s: %s\n" % (name, "null" if v is None else "%.4g" % v))
    os.replace(os.path.join(a.output, "summary.yaml.tmp"), os.path.join(a.output, "summary.yaml"))
    print("mujoco_push: %g s simulated, first floor contact of %s at %s s -> %s"
          % (data.time, links[0], first[links[0]], a.output))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
