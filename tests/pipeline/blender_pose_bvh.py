"""Runs inside Blender: imports a BVH with Blender's own importer and prints, as one JSON line, where
Blender puts every bone's head at the given frames, so that a test can compare the pose Blender
shows with the file's FK.

    blender -b --factory-startup --python-exit-code 3 --python blender_pose_bvh.py -- FILE.bvh FRAME...

The import keeps the file's axes (axis_forward='Y', axis_up='Z' is Blender's identity conversion),
so heads are in the file's units and frame. FRAME counts from 0 (the file's first frame is the
importer's frame_start, 1). DESIGN §4.1: the importer opens files with mode 'rU', which Debian's
Python 3.11 rejects, so `open` is wrapped to drop the 'U'.
"""
import builtins
import json
import sys

_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str):
        mode = mode.replace("U", "")
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

import bpy  # noqa: E402  (after the wrapper, which the importer's module must see)

arguments = sys.argv[sys.argv.index("--") + 1:]
path, frames = arguments[0], [int(f) for f in arguments[1:]]

bpy.ops.import_anim.bvh(filepath=path, axis_forward="Y", axis_up="Z", frame_start=1)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    raise SystemExit(f"expected one armature, found {len(armatures)}")
armature = armatures[0]
poses = {}
for frame in frames:
    bpy.context.scene.frame_set(1 + frame)
    poses[str(frame)] = {bone.name: list(armature.matrix_world @ bone.head) for bone in armature.pose.bones}
print("POSES " + json.dumps(poses))
