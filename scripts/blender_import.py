"""Imports a tentou BVH (`tentou bvh`) into Blender and, optionally, renders it headless.

    blender -b --python scripts/blender_import.py -- FALL.bvh [--render DIR] [--frames 1,15,30]
            [--video OUT.mp4] [--size 480x360] [--samples 16] [--save OUT.blend]

Without -b it opens Blender with the fall loaded. What it does, and why:
- Blender 3.4's BVH importer (Debian 12) opens the file with mode 'rU', which Python 3.11
  refuses ("invalid mode"): the importer's open() is shimmed to drop the 'U' for the import.
- The scene's frame rate and frame range are set from the file's Frame Time and Frames (by
  default Blender would play a 30 fps BVH at its scene's 24 fps, 25 % slow).
- tentou's BVH is y-up in metres; Blender's importer turns it z-up (axis_up Y, forward -Z).
- Bones do not render, so each gets a rod along it (parented to the bone) and the scene a
  floor, a sun and a camera that follows the root from the side.
- --render writes DIR/frame_NNNN.png for --frames (default: first, middle, last); --video
  renders the whole range as H.264 MP4 through Blender's FFmpeg. Cycles on the CPU, so no
  GPU or display is needed.
It prints one line "blender_import: ..." with the fps, the frame range, the bone count and
what it rendered, which `make check-blender` reads.
"""
import argparse
import builtins
import math
import os
import sys

import bpy
import mathutils


def read_timing(path):
    """Frames and Frame Time from the BVH's MOTION section."""
    frames, frame_time = None, None
    with builtins.open(path) as f:
        for line in f:
            key, _, value = line.strip().partition(":")
            if key == "Frames":
                frames = int(value)
            elif key == "Frame Time":
                frame_time = float(value)
                break
    if not frames or not frame_time or frame_time <= 0:
        raise SystemExit("blender_import: %s has no Frames / Frame Time" % path)
    return frames, frame_time


def import_bvh(path):
    """Blender's own importer, its 'rU' open() shimmed for Python 3.11."""
    import io_anim_bvh.import_bvh as importer

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    saved = importer.__dict__.get("open")
    importer.open = open_without_u
    try:
        bpy.ops.import_anim.bvh(filepath=path, axis_forward="-Z", axis_up="Y",
                                update_scene_fps=True, update_scene_duration=True,
                                use_fps_scale=False, rotate_mode="NATIVE")
    finally:
        if saved is None:
            del importer.open
        else:
            importer.open = saved
    return bpy.context.object


def set_timing(scene, frames, frame_time):
    fps = max(1, round(1.0 / frame_time))
    scene.render.fps = fps
    scene.render.fps_base = fps * frame_time  # fps / fps_base = 1 / frame_time exactly
    scene.frame_start = 1
    scene.frame_end = frames


def add_rods(arm):
    """A rod along every bone, so that the body renders."""
    mat = bpy.data.materials.new("tentou_body")
    mat.diffuse_color = (0.85, 0.6, 0.45, 1.0)
    for bone in arm.data.bones:
        length = max(bone.length, 0.02)
        radius = min(max(0.12 * length, 0.025), 0.07)
        bpy.ops.mesh.primitive_cylinder_add(vertices=12, radius=radius, depth=length)
        rod = bpy.context.object
        rod.name = "rod_" + bone.name
        rod.data.materials.append(mat)
        rod.parent = arm
        rod.parent_type = "BONE"
        rod.parent_bone = bone.name
        # a bone child sits at the bone's tail, in the bone's axes (y along the bone)
        rod.matrix_parent_inverse = mathutils.Matrix.Identity(4)
        rod.location = (0.0, -0.5 * length, 0.0)
        rod.rotation_euler = (math.pi / 2, 0.0, 0.0)


def root_path(scene, arm):
    """World positions of the root bone's head over the frame range."""
    root = arm.pose.bones[0]
    out = []
    for frame in range(scene.frame_start, scene.frame_end + 1):
        scene.frame_set(frame)
        out.append(arm.matrix_world @ root.head)
    return out


def stage(scene, arm, size, samples):
    path = root_path(scene, arm)
    lo = mathutils.Vector([min(p[i] for p in path) for i in range(3)])
    hi = mathutils.Vector([max(p[i] for p in path) for i in range(3)])
    mid = (lo + hi) / 2
    mid.z = 0.6
    bpy.ops.mesh.primitive_plane_add(size=20, location=(mid.x, mid.y, 0.0))
    floor = bpy.data.materials.new("tentou_floor")
    floor.diffuse_color = (0.55, 0.6, 0.65, 1.0)
    bpy.context.object.data.materials.append(floor)
    bpy.ops.object.light_add(type="SUN", location=(mid.x, mid.y, 5.0))
    bpy.context.object.data.energy = 3.0
    bpy.context.object.rotation_euler = (0.5, 0.3, 0.0)
    target = bpy.data.objects.new("tentou_target", None)
    scene.collection.objects.link(target)
    target.location = mid
    span = max((hi - lo).length, 1.5)
    # from the side of the fall: across the root's travel (or along -y when it barely moves)
    travel = (path[-1] - path[0]).to_2d()
    side = mathutils.Vector((-travel.y, travel.x)).normalized() if travel.length > 0.2 \
        else mathutils.Vector((0.0, -1.0))
    eye = mid.to_2d() + side * (2.2 * span + 1.5)
    bpy.ops.object.camera_add(location=(eye.x, eye.y, 1.3))
    cam = bpy.context.object
    track = cam.constraints.new("TRACK_TO")
    track.target = target
    track.track_axis = "TRACK_NEGATIVE_Z"
    track.up_axis = "UP_Y"
    scene.camera = cam
    world = scene.world or bpy.data.worlds.new("tentou_world")
    scene.world = world
    world.color = (0.8, 0.85, 0.9)
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100


def render_stills(scene, directory, frames):
    os.makedirs(directory, exist_ok=True)
    scene.render.image_settings.file_format = "PNG"
    written = []
    for frame in frames:
        scene.frame_set(frame)
        scene.render.filepath = os.path.join(os.path.abspath(directory), "frame_%04d.png" % frame)
        bpy.ops.render.render(write_still=True)
        written.append(scene.render.filepath)
    return written


def render_video(scene, path):
    scene.render.image_settings.file_format = "FFMPEG"
    scene.render.ffmpeg.format = "MPEG4"
    scene.render.ffmpeg.codec = "H264"
    scene.render.filepath = os.path.abspath(path)
    scene.render.use_file_extension = False  # the file is the name given, as given
    bpy.ops.render.render(animation=True)
    return path


def main(argv):
    ap = argparse.ArgumentParser(prog="blender_import.py")
    ap.add_argument("bvh")
    ap.add_argument("--render", metavar="DIR", help="write stills of --frames into DIR")
    ap.add_argument("--frames", help="comma-separated frames (default: first, middle, last)")
    ap.add_argument("--video", metavar="OUT.mp4", help="render the whole fall as a video")
    ap.add_argument("--size", default="480x360", help="render size WxH (default 480x360)")
    ap.add_argument("--samples", type=int, default=16, help="Cycles samples (default 16)")
    ap.add_argument("--save", metavar="OUT.blend", help="save the scene")
    a = ap.parse_args(argv)
    try:
        size = tuple(int(x) for x in a.size.lower().split("x"))
        assert len(size) == 2 and min(size) > 0
    except (ValueError, AssertionError):
        raise SystemExit("blender_import: --size needs WxH, e.g. 480x360")
    frames, frame_time = read_timing(a.bvh)
    # an empty scene: Blender's start-up cube, camera and light would be in the picture
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    arm = import_bvh(os.path.abspath(a.bvh))
    set_timing(scene, frames, frame_time)
    add_rods(arm)
    stage(scene, arm, size, a.samples)
    done = []
    if a.render:
        if a.frames:
            wanted = [int(x) for x in a.frames.split(",") if x.strip()]
        else:
            wanted = [scene.frame_start, (scene.frame_start + scene.frame_end) // 2,
                      scene.frame_end]
        bad = [f for f in wanted if not scene.frame_start <= f <= scene.frame_end]
        if bad:
            raise SystemExit("blender_import: frames %s outside %d..%d"
                             % (bad, scene.frame_start, scene.frame_end))
        done += render_stills(scene, a.render, wanted)
    if a.video:
        done.append(render_video(scene, a.video))
    if a.save:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(a.save))
        done.append(a.save)
    scene.frame_set(scene.frame_start)
    print("blender_import: %s: fps %g (%d/%g), frames %d..%d, %d bones, wrote %s"
          % (a.bvh, scene.render.fps / scene.render.fps_base, scene.render.fps,
             scene.render.fps_base, scene.frame_start, scene.frame_end, len(arm.data.bones),
             ", ".join(done) if done else "nothing"))


if __name__ == "__main__":
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    try:
        main(argv)
    except SystemExit as e:
        # blender -b keeps running after a script error unless told; exit with the status
        if e.code not in (None, 0):
            print(e.code if isinstance(e.code, str) else "blender_import: failed")
            sys.stdout.flush()
            os._exit(1)
    except Exception:
        import traceback
        traceback.print_exc()
        sys.stdout.flush()
        os._exit(1)
