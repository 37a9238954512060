"""Compares tentou's accelerations with MuJoCo's on the MJCF that `tentou mjcf` writes.

    python crosscheck_mjcf.py MJCF DUMP [--tol T]

DUMP is the output of crosscheck_mjcf (JSON lines: a model line, then per state q, v, tau,
qacc = ABA and qacc_full = ABA with joint friction and the reflex PD). MuJoCo loads the MJCF
as it is, with its constraints (contacts, joint limits) disabled: the check is of the
unconstrained dynamics, where the two must agree to rounding. Two checks per state:
- aba: joint damping and actuation off, tau as qfrc_applied, against qacc;
- forward: the file as written (joint damping, position actuators with ctrl = the keyframe's
  reflex targets), tau as qfrc_applied, against qacc_full.
The error is max|tentou - MuJoCo| / max|MuJoCo| per state; exit 1 past the tolerance.
MuJoCo's free joint has its linear velocity in world axes (tentou's in the root frame): v_mj =
T v with T = diag(R, 1, ...), a_mj = T (a + [w x v_lin; 0]), tau_mj = T^-T tau.
"""
import argparse
import json
import sys

import numpy as np
import mujoco


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("mjcf")
    ap.add_argument("dump")
    ap.add_argument("--tol", type=float, default=1e-9)
    args = ap.parse_args(argv)
    with open(args.dump) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    head, states = lines[0], lines[1:]
    model = mujoco.MjModel.from_xml_path(args.mjcf)
    assert model.nq == head["nq"] and model.nv == head["nv"], "sizes differ"
    key = model.key("stance")
    ctrl = np.array(model.key_ctrl[key.id])
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    data = mujoco.MjData(model)
    nv, fl = model.nv, head["floating"]
    iq = list(range(7 if fl else 0)) + [int(model.jnt_qposadr[model.joint(n).id])
                                         for n in head["dofs"]]
    iv = list(range(6 if fl else 0)) + [int(model.jnt_dofadr[model.joint(n).id])
                                         for n in head["dofs"]]
    damping = model.dof_damping.copy()
    worst = {"aba": (0.0, -1), "forward": (0.0, -1)}
    for k, st in enumerate(states):
        q, v, tau = (np.array(st[x], dtype=float) for x in ("q", "v", "tau"))
        T = np.eye(nv)
        if fl:
            R = np.zeros(9)
            mujoco.mju_quat2Mat(R, q[3:7])
            T[0:3, 0:3] = R.reshape(3, 3)
        for check, want in (("aba", "qacc"), ("forward", "qacc_full")):
            on = check == "forward"
            model.dof_damping[:] = damping if on else 0.0
            if on:
                model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
            else:
                model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
            data.qpos[iq] = q
            data.qvel[iv] = T @ v
            data.qfrc_applied[iv] = np.linalg.solve(T.T, tau)
            data.ctrl[:] = ctrl
            mujoco.mj_forward(model, data)
            a = np.linalg.solve(T, data.qacc[iv])
            if fl:
                a[0:3] -= np.cross(v[3:6], v[0:3])
            ref = np.array(st[want])
            e = float(np.max(np.abs(a - ref)) / max(np.max(np.abs(ref)), 1e-300))
            if not e <= worst[check][0] and (e > worst[check][0] or e != e):
                worst[check] = (e, k)
    print("MuJoCo %s vs tentou on %s: model '%s', nq %d, nv %d, %d random states, constraints off"
          % (mujoco.__version__, args.mjcf, head["model"], head["nq"], head["nv"], len(states)))
    ok = True
    for check in ("aba", "forward"):
        e, k = worst[check]
        bad = not e <= args.tol
        ok = ok and not bad
        print("  %-8s max relative error %.3e (state %d)%s"
              % (check, e, k, "  FAIL > %.0e" % args.tol if bad else ""))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
