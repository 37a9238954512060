"""Reads a BVH file with bvhio and compares it with tentou's joint positions.

usage: check_bvhio.py FILE.bvh POSITIONS.csv JOINTS FRAMES

POSITIONS.csv has the columns frame,joint,x,y,z (BVH axes, metres), one row per joint and
frame, as tentou's own kinematics put them. bvhio builds its own joint hierarchy from the file
(readAsHierarchy) and loadPose(frame) sets every joint's world transform; PositionWorld is the
joint's origin in world space. bvhio keeps vectors in single precision, hence the tolerance.
"""
import csv
import sys

import bvhio

TOLERANCE = 1e-4  # metres; float32 arithmetic over a 6-joint chain stays well below this


def main():
    path, positions, joints, frames = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    want = {}
    with open(positions, newline="") as f:
        for row in csv.DictReader(f):
            want[(int(row["frame"]), row["joint"])] = (float(row["x"]), float(row["y"]), float(row["z"]))

    bvh = bvhio.readAsBvh(path)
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
                errors.append(f"joint {joint.Name} is not in {positions}")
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
