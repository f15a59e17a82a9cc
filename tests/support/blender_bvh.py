"""Inside Blender, for the tests' Blender scripts (tests/motion/blender_import_bvh.py,
tests/pipeline/blender_pose_bvh.py): a BVH imported with Blender's own importer, as the one
armature it builds. DESIGN §4.1: the importer opens files with mode 'rU', which Debian's
Python 3.11 rejects, so `open` is wrapped to drop the 'U' before the importer's module loads.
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


def arguments():
    """The script's own arguments: those after Blender's `--`."""
    return sys.argv[sys.argv.index("--") + 1:]


def import_armature(path, **options):
    """Imports `path` (bpy.ops.import_anim.bvh with `options`) and returns its armature."""
    bpy.ops.import_anim.bvh(filepath=path, **options)
    armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    if len(armatures) != 1:
        raise SystemExit(f"expected one armature, found {len(armatures)}")
    return armatures[0]
