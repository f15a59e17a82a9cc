#!/usr/bin/env python3
"""An amateur_val set turned about the vertical (issue 14: dancers facing another way), offline.

Writes OUT/bvh/ (the amateur copies, read from AMATEUR_DIR: bvh.tar.xz extracted) and OUT/pro/ (their professionals) turned by DEGREES about +y
— the root's track p' = R p and its rotation R·R_root (its three rotation channels rewritten in
their own order), the rest unchanged: the same dances in a world turned about the up axis — and
OUT/manifest.json, the manifest with the professionals, songs and gt_index files pointing there or
back to the set (absolute paths). Timing is untouched, so gt_index stays. Pure Python (no numpy on
the dev VM); each root must have 3 position and 3 rotation channels (AIST++).
  scripts/experiments/turn_bvh.py ../shared/data/amateur_val/manifest.json AMATEUR_DIR OUT DEGREES
  build/release/bin/eval --manifest OUT/manifest.json --amateur-dir OUT/bvh --model data/models
"""
import json
import math
import os
import sys


def axis_matrix(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return {"X": [[1, 0, 0], [0, c, -s], [0, s, c]],
            "Y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "Z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]


def product(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def euler(matrix, order):
    """Intrinsic angles (degrees) of `order` ("ZYX": R = Rz·Ry·Rx) for a Tait–Bryan order."""
    i, j, k = ("XYZ".index(a) for a in order)
    sign = 1 if (j - i) % 3 == 1 else -1  # an even permutation
    middle = math.asin(max(-1.0, min(1.0, sign * matrix[i][k])))
    first = math.atan2(-sign * matrix[j][k], matrix[k][k])
    last = math.atan2(-sign * matrix[i][j], matrix[i][i])
    return [math.degrees(first), math.degrees(middle), math.degrees(last)]


def turn(text, degrees):
    lines = text.split("\n")
    channels = next(l.split() for l in lines if l.strip().startswith("CHANNELS"))
    names = channels[2:]
    positions = [names.index(a + "position") for a in "XYZ"]
    rotations = [n for n in names if n.endswith("rotation")]
    order = "".join(n[0] for n in rotations)
    columns = [names.index(n) for n in rotations]
    up = axis_matrix("Y", degrees)
    start = lines.index("MOTION") + 3
    for row in range(start, len(lines)):
        values = lines[row].split()
        if not values:
            continue
        v = [float(x) for x in values]
        p = [v[c] for c in positions]
        for a in range(3):
            v[positions[a]] = sum(up[a][b] * p[b] for b in range(3))
        root = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        for axis, c in zip(order, columns):
            root = product(root, axis_matrix(axis, v[c]))
        for c, angle in zip(columns, euler(product(up, root), order)):
            v[c] = angle
        lines[row] = " ".join("%.6f" % x for x in v)
    return "\n".join(lines)


def turn_file(source, target, degrees):
    with open(source) as f:
        text = f.read()
    with open(target, "w") as f:
        f.write(turn(text, degrees))


def main(manifest_path, amateur_dir, out, degrees):
    manifest = json.load(open(manifest_path))
    base = os.path.dirname(os.path.abspath(manifest_path))
    for folder in ("bvh", "pro"):
        os.makedirs(os.path.join(out, folder), exist_ok=True)
    for item in manifest["items"]:
        source = os.path.join(amateur_dir, item["bvh"])
        turn_file(source, os.path.join(out, "bvh", item["bvh"]), float(degrees))
        pro = os.path.normpath(os.path.join(base, item["professional_bvh"]))
        turned_pro = os.path.join(os.path.abspath(out), "pro", os.path.basename(pro))
        if not os.path.exists(turned_pro):
            turn_file(pro, turned_pro, float(degrees))
        item["professional_bvh"] = turned_pro
        item["song_file"] = os.path.normpath(os.path.join(base, item["song_file"]))
        item["gt_index"] = os.path.normpath(os.path.join(base, item["gt_index"]))
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1)
    print(f"{len(manifest['items'])} copies and their professionals turned by {degrees} degrees into {out}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
