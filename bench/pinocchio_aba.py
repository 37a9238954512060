"""Pinocchio's ABA on the URDF that bench_dynamics exported, and tentou's ABA relative to it.

Reads $TN_BENCH_DIR/dynamics.urdf (written by bench_dynamics) and times, on random states
(unit root quaternion, joint angles in [-3, 3], normal velocities and torques):

  loop in C++    pinocchio.abaInParallel with one thread over a batch of states stored as
                 the columns of preallocated arrays: Pinocchio's own loop, no Python per call.
                 This is the reference of the ratio.
  Python loop    pinocchio.aba called from Python on preallocated arrays, minus the same loop
                 on a one-body model (a free flyer alone), i.e. minus the cost of a Python call
                 of the same shape: a cross-check of the first number.
  tentou         $TN_BENCH_DIR/bench_dynamics --serve-aba, asked for one batch of ABAs between
                 Pinocchio's batches, so that both see the same load on the machine.

Each figure is the median over REPS rounds (one batch of each per round); the ratio is the
median of the per-round ratios. Prints "skipped" rows when numpy or pinocchio is missing.
"""
import os
import statistics
import subprocess
import sys
import time

BATCH = 1000
REPS = 41


def random_states(pin, np, model, n, rng):
    q = np.zeros((model.nq, n), order="F")
    for i in range(n):
        qi = pin.neutral(model)
        qi[0:3] = rng.uniform(-1, 1, 3)
        quat = rng.normal(size=4)
        qi[3:7] = quat / np.linalg.norm(quat)  # x y z w, uniformly random rotation
        qi[7:] = rng.uniform(-3, 3, model.nq - 7)
        q[:, i] = qi
    v = np.asfortranarray(2.0 * rng.normal(size=(model.nv, n)))
    tau = np.asfortranarray(20.0 * rng.normal(size=(model.nv, n)))
    return q, v, tau


def timed(fn):
    t0 = time.perf_counter_ns()
    fn()
    return (time.perf_counter_ns() - t0) / BATCH


def main():
    bench_dir = os.environ.get("TN_BENCH_DIR", "build/bench")
    urdf = os.path.join(bench_dir, "dynamics.urdf")
    server = os.path.join(bench_dir, "bench_dynamics")
    print("pinocchio ABA on %s" % urdf)
    try:
        import numpy as np
        import pinocchio as pin
    except ImportError as e:
        print("  %-24s skipped (%s)" % ("pinocchio ABA", e))
        print("  %-24s skipped" % "tentou ABA / pinocchio")
        return 0
    if not os.path.exists(urdf):
        print("  %-24s skipped (run bench_dynamics first)" % "pinocchio ABA")
        return 0
    rng = np.random.default_rng(7)
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    q, v, tau = random_states(pin, np, model, BATCH, rng)
    print("  pinocchio %s, model nq %d nv %d, median of %d rounds of %d calls"
          % (pin.__version__, model.nq, model.nv, REPS, BATCH))

    # the candidates, each a function timing one batch
    cands = {}
    if hasattr(pin, "abaInParallel") and hasattr(pin, "ModelPool"):
        pool = pin.ModelPool(model, 1)
        acc = np.zeros((model.nv, BATCH), order="F")
        cands["par"] = lambda: timed(lambda: pin.abaInParallel(1, pool, q, v, tau, acc))
    cols = [(np.ascontiguousarray(q[:, i]), np.ascontiguousarray(v[:, i]),
             np.ascontiguousarray(tau[:, i])) for i in range(BATCH)]
    empty = pin.Model()
    empty.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root")
    empty.appendBodyToJoint(1, pin.Inertia.Random(), pin.SE3.Identity())
    edata = empty.createData()
    ecols = [(pin.neutral(empty), np.zeros(6), np.zeros(6))] * BATCH
    aba = pin.aba

    def loop(mod, dat, cs):
        for qq, vv, tt in cs:
            aba(mod, dat, qq, vv, tt)

    cands["loop"] = lambda: timed(lambda: loop(model, data, cols))
    cands["empty"] = lambda: timed(lambda: loop(empty, edata, ecols))
    proc = None
    if os.access(server, os.X_OK):
        proc = subprocess.Popen([server, "--serve-aba"], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, text=True)

        def ask():
            proc.stdin.write("%d\n" % BATCH)
            proc.stdin.flush()
            return float(proc.stdout.readline())
        cands["tentou"] = ask

    for fn in cands.values():  # warm-up
        fn()
    times = {k: [] for k in cands}
    for _ in range(REPS):
        for k, fn in cands.items():
            times[k].append(fn())
    if proc:
        proc.stdin.close()
        proc.wait()

    med = {k: statistics.median(t) for k, t in times.items()}
    if "par" in med:
        print("  %-24s %9.1f ns   (min %.1f)" % ("ABA, loop in C++", med["par"], min(times["par"])))
    else:
        print("  %-24s skipped (no abaInParallel in this build)" % "ABA, loop in C++")
    net = [a - b for a, b in zip(times["loop"], times["empty"])]
    print("  %-24s %9.1f ns   (%.1f per call minus %.1f for a one-body call)"
          % ("ABA, Python loop", statistics.median(net), med["loop"], med["empty"]))
    ref = times["par"] if "par" in times else net
    if "tentou" in times:
        print("  %-24s %9.1f ns   (min %.1f; same rounds)"
              % ("tentou ABA", med["tentou"], min(times["tentou"])))
        ratio = statistics.median([a / b for a, b in zip(times["tentou"], ref)])
        print("  %-24s %9.2f      (target <= 0.5)" % ("tentou ABA / pinocchio", ratio))
    else:
        print("  %-24s skipped (no %s)" % ("tentou ABA / pinocchio", server))
    return 0


if __name__ == "__main__":
    sys.exit(main())
