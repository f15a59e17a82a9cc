"""Runs inside Blender: imports a BVH with Blender's own importer and checks what it built.

    blender -b --factory-startup --python-exit-code 3 --python blender_import_bvh.py -- \
        FILE.bvh FRAMES JOINT_NAME...

Exits 0 when the armature has exactly the given bones (names as written) and the action spans
FRAMES frames; 3 otherwise.
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
import blender_bvh  # noqa: E402  (tests/support)

arguments = blender_bvh.arguments()
path, frames, names = arguments[0], int(arguments[1]), arguments[2:]
armature = blender_bvh.import_armature(path)
bones = [bone.name for bone in armature.data.bones]
start, end = armature.animation_data.action.frame_range
imported = int(round(end - start)) + 1
print(f"blender imported {path}: {len(bones)} bones, {imported} frames")
if sorted(bones) != sorted(names):
    raise RuntimeError(f"bones {bones} differ from the joints {names}")
if imported != frames:
    raise RuntimeError(f"{imported} frames imported, {frames} written")
