"""Compares tentou's dynamics with Pinocchio's or MuJoCo's on the exported URDF.

    python crosscheck.py ENGINE URDF DUMP [--tol T] [--bound-mass KG] [--bound-inertia KGM2]

ENGINE is "pinocchio" or "mujoco"; DUMP is the output of crosscheck_dump (JSON lines: a model
line, then one line per state with q, v, tau, qacc = ABA, a, rnea = RNEA(a), M = CRBA, and
qacc_x = ABA with random link forces xfrc). For each state and each of ABA, ABA with link forces
(aba_xfrc), CRBA and RNEA the relative error is max|tentou - engine| divided by
max|engine|; the script prints the largest over the states and exits 1 when one exceeds the
tolerance (default 1e-8). --bound-mass and --bound-inertia give Pinocchio's bodies the lower
bounds `tentou urdf` gives its links (MuJoCo's boundmass and boundinertia): a lighter body gets
the bound at its centre of mass, a principal moment below the bound is raised to it. With MuJoCo, ABA is checked as RNEA_mujoco(q, v, ABA_tentou(tau))
against tau, a backward error (see Mujoco.checked). It exits 77 when the engine cannot be imported.

Conventions mapped here (tentou: include/tentou/dynamics.h):
- tentou q = [p, quat w x y z, joints], v = [root linear, root angular] both in the root frame.
- Pinocchio free flyer: q = [p, quat x y z w, joints], v as tentou's; forces likewise.
- MuJoCo free joint: q = [p, quat w x y z, joints], v = [linear in WORLD axes, angular in the
  body frame]; so v_mj = T v with T = diag(R, 1, 1), a_mj = T (a + [w x v_lin; 0]),
  tau = T^T tau_mj and M = T^T M_mj T.
Joints are matched by name (URDF joint = tentou DOF): each engine orders its tree its own way.
"""
import json
import sys


def rel(x, ref):
    import numpy as np
    scale = float(np.max(np.abs(ref)))
    return float(np.max(np.abs(np.asarray(x) - np.asarray(ref)))) / (scale if scale > 0 else 1.0)


def load_dump(path):
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return (lines[0], lines[1:]) if lines else (None, [])


class Pinocchio:
    name = "pinocchio"
    checked = ("aba", "aba_xfrc", "crba", "rnea")
    notes = {}

    def __init__(self, urdf, head, bound_mass=0.0, bound_inertia=0.0):
        import numpy as np
        import pinocchio as pin
        self.np, self.pin = np, pin
        if head["floating"]:
            self.model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
        else:
            self.model = pin.buildModelFromUrdf(urdf)
        # each joint's body (its fixed children merged in, as tentou's link) bounded from below
        for j in range(1, self.model.njoints):
            Y = self.model.inertias[j]
            mass, I = max(Y.mass, bound_mass), Y.inertia.copy()
            lam, V = np.linalg.eigh(I)
            if bound_inertia > 0 and lam.min() < bound_inertia:
                I = V @ np.diag(np.maximum(lam, bound_inertia)) @ V.T
            if mass != Y.mass or not np.array_equal(I, Y.inertia):
                self.model.inertias[j] = pin.Inertia(mass, Y.lever, I)
        self.model.gravity.linear = np.array(head["gravity"], dtype=float)
        self.data = self.model.createData()
        nroot_q, nroot_v = (7, 6) if head["floating"] else (0, 0)
        assert self.model.nq == head["nq"] and self.model.nv == head["nv"], "sizes differ"
        # tentou index -> engine index
        self.iq = list(range(nroot_q))
        self.iv = list(range(nroot_v))
        if head["floating"]:
            self.iq[3:7] = [6, 3, 4, 5]  # w x y z -> slots of x y z w
        for name in head["dofs"]:
            jid = self.model.getJointId(name)
            assert jid < self.model.njoints, "joint %s missing in the URDF model" % name
            self.iq.append(self.model.joints[jid].idx_q)
            self.iv.append(self.model.joints[jid].idx_v)
        # the joint each link hangs from: the free flyer (id 1) or fixed base (0) for the root
        self.link_joint = [self.model.getJointId(head["dofs"][d]) if d >= 0
                           else (1 if head["floating"] else 0) for d in head["link_dof"]]

    def run(self, st):
        np, pin = self.np, self.pin
        q = np.zeros(self.model.nq)
        q[self.iq] = st["q"]
        v, tau, a = (np.zeros(self.model.nv) for _ in range(3))
        v[self.iv], tau[self.iv], a[self.iv] = st["v"], st["tau"], st["a"]
        qacc = pin.aba(self.model, self.data, q, v, tau)[self.iv]
        rnea = pin.rnea(self.model, self.data, q, v, a)[self.iv]
        M = pin.crba(self.model, self.data, q).copy()
        M = np.triu(M) + np.triu(M, 1).T  # Pinocchio fills the upper triangle
        M = M[np.ix_(self.iv, self.iv)]
        Mt = np.array(st["M"]).reshape(len(self.iv), len(self.iv))
        # link forces: Pinocchio takes them per joint, in the joint (= child link) frame
        fext = pin.StdVec_Force()
        for _ in range(self.model.njoints):
            fext.append(pin.Force.Zero())
        # in Pinocchio's own joint frames (a URDF's frames need not be parallel to tentou's
        # link frames; their origins, the joint centres, are the same points)
        xf = np.array(st["xfrc"]).reshape(-1, 6)
        pin.forwardKinematics(self.model, self.data, q)
        for link, jid in enumerate(self.link_joint):
            rot = self.data.oMi[jid].rotation
            fext[jid] = pin.Force(rot.T @ xf[link, 0:3], rot.T @ xf[link, 3:6])
        qacc_x = pin.aba(self.model, self.data, q, v, tau, fext)[self.iv]
        return {"aba": rel(st["qacc"], qacc), "aba_xfrc": rel(st["qacc_x"], qacc_x),
                "crba": rel(Mt, M), "rnea": rel(st["rnea"], rnea)}


def spec_root_id(model):
    # the root link is the world body's first child: body 1
    return 1


class Mujoco:
    name = "mujoco"
    # MuJoCo's model differs by the bound mass of the massless links (tentou/urdf.h), which an
    # ill-conditioned M (a 3-DOF joint near gimbal lock) amplifies in the accelerations; so ABA
    # is checked backwards: MuJoCo's inverse dynamics of tentou's accelerations gives tau back,
    # the residual measured against max_i (|M| |a|)_i + max |tau|
    checked = ("aba", "aba_xfrc", "crba", "rnea")
    notes = {"aba_fwd": "MuJoCo's own forward dynamics, conditioning-bound"}

    def __init__(self, urdf, head):
        import numpy as np
        import mujoco
        self.np, self.mj = np, mujoco
        spec = mujoco.MjSpec.from_file(urdf)
        self.floating = head["floating"]
        if self.floating:
            # a URDF has no root joint; the root link is the world body's first child
            spec.worldbody.first_body().add_freejoint()
        self.model = spec.compile()
        self.model.opt.gravity[:] = head["gravity"]
        # the constraint solver (joint limits, box contacts) stays out: unconstrained dynamics
        self.model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
        self.data = mujoco.MjData(self.model)
        assert self.model.nq == head["nq"] and self.model.nv == head["nv"], "sizes differ"
        nroot = (7, 6) if self.floating else (0, 0)
        self.iq, self.iv = list(range(nroot[0])), list(range(nroot[1]))
        for name in head["dofs"]:
            j = self.model.joint(name)
            self.iq.append(int(self.model.jnt_qposadr[j.id]))
            self.iv.append(int(self.model.jnt_dofadr[j.id]))
        self.link_body = []
        for d in head["link_dof"]:
            jid = self.model.joint(head["dofs"][d]).id if d >= 0 else None
            self.link_body.append(int(self.model.jnt_bodyid[jid]) if jid is not None
                                  else int(spec_root_id(self.model)))

    def run(self, st):
        np, mj, m, d = self.np, self.mj, self.model, self.data
        nv = m.nv
        qt, vt, taut, at = (np.array(st[k], dtype=float) for k in ("q", "v", "tau", "a"))
        T = np.eye(nv)
        if self.floating:
            R = np.zeros(9)
            mj.mju_quat2Mat(R, qt[3:7])
            T[0:3, 0:3] = R.reshape(3, 3)
        w, vl = vt[3:6], vt[0:3]
        d.qpos[self.iq] = qt
        d.qvel[:] = 0
        d.qvel[self.iv] = T @ vt
        d.qfrc_applied[:] = 0
        # tau_tn = T^T tau_mj  =>  tau_mj = T^-T tau_tn (T is orthogonal on the root block)
        d.qfrc_applied[self.iv] = np.linalg.solve(T.T, taut)
        mj.mj_forward(m, d)
        qacc_mj = d.qacc_smooth[self.iv].copy()
        # a_tn: the linear part is the rate of the root-frame velocity
        qacc = np.linalg.solve(T, qacc_mj)
        if self.floating:
            qacc[0:3] -= np.cross(w, vl)

        def rne(acc):  # tentou-convention accelerations in, tentou-convention forces out
            am = T @ acc
            if self.floating:
                am[0:3] = T[0:3, 0:3] @ (acc[0:3] + np.cross(w, vl))
            d.qacc[:] = 0
            d.qacc[self.iv] = am
            out = np.zeros(nv)
            mj.mj_rne(m, d, 1, out)
            return T.T @ out[self.iv]

        M_mj = np.zeros((nv, nv))
        try:
            mj.mj_fullM(m, d, M_mj)  # MuJoCo >= 3.4 signature
        except TypeError:
            mj.mj_fullM(m, M_mj, d.qM)
        M_mj = M_mj[np.ix_(self.iv, self.iv)]
        M = T.T @ M_mj @ T
        Mt = np.array(st["M"]).reshape(nv, nv)
        def backward(acc, frc):
            # the residual against the size of the terms it sums (|M| |a| + |tau|)
            scale = float(np.max(np.abs(M) @ np.abs(acc)) + np.max(np.abs(frc)))
            return float(np.max(np.abs(rne(acc) - frc))) / scale

        # link forces as generalized forces: each at its link origin, by MuJoCo's Jacobians
        xf = np.array(st["xfrc"]).reshape(-1, 6)
        pos = np.array(st["link_pos"]).reshape(-1, 3)
        qfrc = np.zeros(nv)
        for link, body in enumerate(self.link_body):
            mj.mj_applyFT(m, d, xf[link, 0:3].copy(), xf[link, 3:6].copy(), pos[link].copy(),
                          body, qfrc)
        tau_x = taut + T.T @ qfrc[self.iv]
        return {"aba": backward(np.array(st["qacc"]), taut),
                "aba_xfrc": backward(np.array(st["qacc_x"]), tau_x),
                "aba_fwd": rel(st["qacc"], qacc),
                "crba": rel(Mt, M), "rnea": rel(st["rnea"], rne(at))}


def main(argv):
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("engine", choices=["pinocchio", "mujoco"])
    ap.add_argument("urdf")
    ap.add_argument("dump")
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--bound-mass", type=float, default=0.0)
    ap.add_argument("--bound-inertia", type=float, default=0.0)
    args = ap.parse_args(argv)
    try:
        __import__(args.engine)
    except ImportError as e:
        print("skipped: cannot import %s (%s)" % (args.engine, e))
        return 77
    import numpy as np
    head, states = load_dump(args.dump)
    if head is None or not states:
        print("FAIL: %s holds no states to compare" % args.dump)
        return 1
    if args.engine == "pinocchio":
        eng = Pinocchio(args.urdf, head, args.bound_mass, args.bound_inertia)
    elif args.bound_mass or args.bound_inertia:
        print("FAIL: --bound-mass and --bound-inertia are for Pinocchio")
        return 1
    else:
        eng = Mujoco(args.urdf, head)
    worst = {}
    for k, st in enumerate(states):
        for key, e in eng.run(st).items():
            if key not in worst or e > worst[key][0] or e != e:
                worst[key] = (e, k)
    ok = True
    print("%s vs tentou on %s: model '%s', nq %d, nv %d, %d random states"
          % (args.engine, args.urdf, head["model"], head["nq"], head["nv"], len(states)))
    for key in eng.checked:
        if key not in worst:
            print("FAIL: %s was never compared" % key)
            ok = False
    for key in sorted(worst):
        e, k = worst[key]
        checked = key in eng.checked
        bad = checked and not (e <= args.tol)
        ok = ok and not bad
        print("  %-8s max relative error %.3e (state %d)%s%s"
              % (key, e, k, "" if checked else "  (not checked: %s)" % eng.notes[key],
                 "  FAIL > %.0e" % args.tol if bad else ""))
    if not ok and all(key in worst for key in eng.checked):
        k = max(worst[key] for key in eng.checked)[1]
        print("  worst state %d: q = %s" % (k, json.dumps(states[k]["q"])))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
