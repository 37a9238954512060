"""A robot's contact boxes as tentou imports them against Pinocchio's collision geometry.

    urdf_boxes.py ROBOT.urdf TENTOU.urdf PACKAGE_DIR

ROBOT.urdf is the robot's own file, TENTOU.urdf the one `tentou urdf` writes of it (its contact
boxes as collision boxes). Pinocchio (with coal, which reads meshes through assimp) loads both
with a free flyer and places every collision geometry at the neutral pose; per joint, the box
around the original geometries' vertices (a sphere or cylinder by the box around it, as tentou
approximates it) must equal the box around tentou's, to 1e-6 m. Exits 1 otherwise.
"""
import sys

import coal
import numpy as np
import pinocchio as pin

CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)


def boxes(urdf, package_dir):
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    geom = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION,
                                 package_dirs=[package_dir])
    data, gdata = model.createData(), pin.GeometryData(geom)
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateGeometryPlacements(model, data, geom, gdata)
    out = {}
    for k, obj in enumerate(geom.geometryObjects):
        g, M = obj.geometry, gdata.oMg[k]
        if isinstance(g, coal.Box):
            v = CORNERS * np.array(g.halfSide)
        elif isinstance(g, coal.Sphere):
            v = CORNERS * g.radius
        elif isinstance(g, coal.Cylinder):
            v = CORNERS * np.array([g.radius, g.radius, g.halfLength])
        else:
            v = np.array(g.vertices())
        w = v @ M.rotation.T + M.translation
        name = model.names[obj.parentJoint]
        lo, hi = out.get(name, (np.full(3, np.inf), np.full(3, -np.inf)))
        out[name] = (np.minimum(lo, w.min(0)), np.maximum(hi, w.max(0)))
    return out


def main():
    robot, tentou, package_dir = sys.argv[1:4]
    a, b = boxes(robot, package_dir), boxes(tentou, package_dir)
    if set(a) != set(b):
        print("FAIL: boxes on joints %s in %s, %s in tentou's" % (sorted(a), robot, sorted(b)))
        return 1
    worst = max(max(abs(a[n][0] - b[n][0]).max(), abs(a[n][1] - b[n][1]).max()) for n in a)
    print("%s: %d links, tentou's boxes equal Pinocchio's placed geometry to %.1e m"
          % (robot.split("/")[-1], len(a), worst))
    if worst > 1e-6:
        print("FAIL: the boxes differ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
