"""Runs inside Blender: imports a BVH with Blender's own importer and checks what it built.

    blender -b --factory-startup --python-exit-code 3 --python blender_import_bvh.py -- \
        FILE.bvh FRAMES JOINT_NAME...

Exits 0 when the armature has exactly the given bones (names as written) and the action spans
FRAMES frames; 3 otherwise. DESIGN §4.1: Blender's importer opens files with mode 'rU', which
Debian's Python 3.11 rejects, so `open` is wrapped to drop the 'U'.
"""
import builtins
import sys

_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str):
        mode = mode.replace("U", "")
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

import bpy  # noqa: E402  (after the wrapper, which the importer's module must see)

arguments = sys.argv[sys.argv.index("--") + 1:]
path, frames, names = arguments[0], int(arguments[1]), arguments[2:]

bpy.ops.import_anim.bvh(filepath=path)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    raise SystemExit(f"expected one armature, found {len(armatures)}")
bones = [bone.name for bone in armatures[0].data.bones]
start, end = armatures[0].animation_data.action.frame_range
imported = int(round(end - start)) + 1
print(f"blender imported {path}: {len(bones)} bones, {imported} frames")
if sorted(bones) != sorted(names):
    raise RuntimeError(f"bones {bones} differ from the joints {names}")
if imported != frames:
    raise RuntimeError(f"{imported} frames imported, {frames} written")
