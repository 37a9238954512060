"""Reads a BVH file with bvhio and compares it with tentou's joint positions.

usage: check_bvhio.py FILE.bvh POSITIONS.csv JOINTS FRAMES|auto

POSITIONS.csv is either a table frame,joint,x,y,z (BVH axes, metres; one row per joint and
frame) or a tentou trajectory CSV, whose <link>_x,_y,_z columns are the link origins in
tentou's world (z-up, x forward), turned here into BVH axes: X = y, Y = z, Z = x. Either way
the positions come from tentou's own kinematics. Trajectory rows are matched to the BVH frame
at the same time (rows off the frame grid, like an early stop, are skipped); with "auto" the
expected frame count is the number of frame times within the recorded span.

bvhio builds its own joint hierarchy from the file (readAsHierarchy); loadPose(frame) sets every
joint's world transform, and PositionWorld is the joint's origin in world space. bvhio keeps vectors in single precision, hence the tolerance.
"""
import csv
import sys

import bvhio

TOLERANCE = 1e-4  # metres; float32 arithmetic over a 6-joint chain stays well below this


def read_table(path):
    want = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            want[(int(row["frame"]), row["joint"])] = (float(row["x"]), float(row["y"]), float(row["z"]))
    return want


def read_trajectory(path, frame_time):
    """Joint positions keyed by BVH frame, and the frame count the recorded span gives."""
    with open(path, newline="") as f:
        rows = [line for line in f if not line.startswith("#") and line.strip()]
    want = {}
    reader = csv.DictReader(rows)
    links = [c[:-2] for c in reader.fieldnames if c.endswith("_x") and c[:-2] + "_z" in reader.fieldnames
             and c != "root_x"]
    t0 = t = None
    for row in reader:
        t = float(row["time"])
        t0 = t if t0 is None else t0
        frame = round((t - t0) / frame_time)
        if abs(t - t0 - frame * frame_time) > 1e-6:
            continue
        for link in links:
            x, y, z = (float(row[link + a]) for a in ("_x", "_y", "_z"))
            want[(frame, link)] = (y, z, x)
    return want, 1 + int((t - t0) / frame_time + 1e-6)


def main():
    path, positions, joints, frames = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    bvh = bvhio.readAsBvh(path)
    with open(positions) as f:
        is_trajectory = f.readline().startswith("# tentou trajectory")
    if is_trajectory:
        want, span_frames = read_trajectory(positions, bvh.FrameTime)
    else:
        want, span_frames = read_table(positions), None
    frames = span_frames if frames == "auto" else int(frames)

    layout = bvh.Root.layout()
    errors = []
    if len(layout) != joints:
        errors.append(f"{len(layout)} joints, expected {joints}")
    if bvh.FrameCount != frames:
        errors.append(f"{bvh.FrameCount} frames, expected {frames}")
    for joint, _, depth in layout:
        rot = [c for c in joint.Channels if c.endswith("rotation")]
        if len(rot) != 3:
            errors.append(f"joint {joint.Name} has {len(rot)} rotation channels")
        if len(joint.Keyframes) != frames:
            errors.append(f"joint {joint.Name} has {len(joint.Keyframes)} keyframes")

    root = bvhio.readAsHierarchy(path)
    worst, compared = 0.0, 0
    for frame in range(bvh.FrameCount):
        root.loadPose(frame)
        for joint, _, _ in root.layout():
            key = (frame, joint.Name)
            if key not in want:
                errors.append(f"joint {joint.Name} at frame {frame} is not in {positions}")
                continue
            got = joint.PositionWorld
            for axis in range(3):
                worst = max(worst, abs(got[axis] - want[key][axis]))
            compared += 1
    if compared != joints * frames:
        errors.append(f"compared {compared} joint positions, expected {joints * frames}")
    print(f"bvhio: {len(layout)} joints, {bvh.FrameCount} frames, "
          f"max world position error {worst:.3g} m over {compared} joint positions")
    if worst > TOLERANCE:
        errors.append(f"max position error {worst:.3g} m exceeds {TOLERANCE} m")
    for e in errors:
        print("error:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
