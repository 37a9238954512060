"""Pinocchio's ABA on the URDF that bench_dynamics exported, and tentou's ABA relative to it.

Reads $TN_BENCH_DIR/dynamics.urdf and dynamics.txt (written by bench_dynamics). Two timings,
each the median over repetitions, on random states (unit root quaternion, joint angles in
[-3, 3], velocities and torques normal):

  loop in C++    pinocchio.abaInParallel with one thread over a batch of states stored as
                 the columns of preallocated arrays: Pinocchio's own loop, no Python per call.
                 This is the reference of the ratio.
  Python loop    pinocchio.aba called from Python on preallocated arrays, minus the same loop
                 on a one-body model (a free flyer alone), i.e. minus the cost of a Python call
                 of the same shape: a cross-check of the first number.

Prints "skipped" rows when numpy or pinocchio is missing.
"""
import os
import statistics
import sys
import time

BATCH = 1000
REPS = 15


def read_results(path):
    out = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.partition(" ")
            out[key] = value.strip()
    return out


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


def time_parallel(pin, np, model, q, v, tau):
    pool = pin.ModelPool(model, 1)
    a = np.zeros((model.nv, q.shape[1]), order="F")
    pin.abaInParallel(1, pool, q, v, tau, a)  # warm-up
    times = []
    for _ in range(REPS):
        t0 = time.perf_counter_ns()
        pin.abaInParallel(1, pool, q, v, tau, a)
        times.append((time.perf_counter_ns() - t0) / q.shape[1])
    return statistics.median(times)


def time_loop(pin, model, data, cols):
    aba = pin.aba
    times = []
    for _ in range(REPS):
        t0 = time.perf_counter_ns()
        for q, v, tau in cols:
            aba(model, data, q, v, tau)
        times.append((time.perf_counter_ns() - t0) / len(cols))
    return statistics.median(times)


def main():
    bench_dir = os.environ.get("TN_BENCH_DIR", "build/bench")
    urdf = os.path.join(bench_dir, "dynamics.urdf")
    results = os.path.join(bench_dir, "dynamics.txt")
    print("pinocchio ABA on %s" % urdf)
    try:
        import numpy as np
        import pinocchio as pin
    except ImportError as e:
        print("  %-24s skipped (%s)" % ("pinocchio ABA", e))
        print("  %-24s skipped" % "tentou ABA / pinocchio")
        return 0
    if not (os.path.exists(urdf) and os.path.exists(results)):
        print("  %-24s skipped (run bench_dynamics first)" % "pinocchio ABA")
        return 0
    tn = read_results(results)
    rng = np.random.default_rng(7)
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    q, v, tau = random_states(pin, np, model, BATCH, rng)
    print("  pinocchio %s, model nq %d nv %d, median of %d x %d calls"
          % (pin.__version__, model.nq, model.nv, REPS, BATCH))

    t_par = None
    if hasattr(pin, "abaInParallel") and hasattr(pin, "ModelPool"):
        t_par = time_parallel(pin, np, model, q, v, tau)
        print("  %-24s %9.1f ns" % ("ABA, loop in C++", t_par))
    else:
        print("  %-24s skipped (no abaInParallel in this build)" % "ABA, loop in C++")

    cols = [(np.ascontiguousarray(q[:, i]), np.ascontiguousarray(v[:, i]),
             np.ascontiguousarray(tau[:, i])) for i in range(BATCH)]
    empty = pin.Model()
    empty.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root")
    empty.appendBodyToJoint(1, pin.Inertia.Random(), pin.SE3.Identity())
    edata = empty.createData()
    ecols = [(pin.neutral(empty), np.zeros(6), np.zeros(6))] * BATCH
    t_loop = time_loop(pin, model, data, cols)
    t_empty = time_loop(pin, empty, edata, ecols)
    print("  %-24s %9.1f ns   (%.1f per call minus %.1f for a one-body call)"
          % ("ABA, Python loop", t_loop - t_empty, t_loop, t_empty))

    ref = t_par if t_par is not None else t_loop - t_empty
    if "aba_ns" in tn:
        t_tn = float(tn["aba_ns"])
        print("  %-24s %9.1f ns   (bench_dynamics, model '%s')"
              % ("tentou ABA", t_tn, tn.get("model", "?")))
        print("  %-24s %9.2f      (target <= 0.5)" % ("tentou ABA / pinocchio", t_tn / ref))
    return 0


if __name__ == "__main__":
    sys.exit(main())
