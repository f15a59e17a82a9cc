"""Runs inside Blender: imports a BVH with Blender's own importer and prints, as one JSON line, where
Blender puts every bone's head at the given frames, so that a test can compare the pose Blender
shows with the file's FK.

    blender -b --factory-startup --python-exit-code 3 --python blender_pose_bvh.py -- FILE.bvh FRAME...

The import keeps the file's axes (axis_forward='Y', axis_up='Z' is Blender's identity conversion),
so heads are in the file's units and frame. FRAME counts from 0 (the file's first frame is the
importer's frame_start, 1).
"""
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
import blender_bvh  # noqa: E402  (tests/support)
import bpy  # noqa: E402

arguments = blender_bvh.arguments()
path, frames = arguments[0], [int(f) for f in arguments[1:]]
armature = blender_bvh.import_armature(path, axis_forward="Y", axis_up="Z", frame_start=1)
poses = {}
for frame in frames:
    bpy.context.scene.frame_set(1 + frame)
    poses[str(frame)] = {bone.name: list(armature.matrix_world @ bone.head) for bone in armature.pose.bones}
print("POSES " + json.dumps(poses))
