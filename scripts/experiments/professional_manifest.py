#!/usr/bin/env python3
"""The professional dances of an amateur_val manifest as their own amateurs (issue 15, docs/training.md §5).

Writes OUT/manifest.json (the same schema), one item per distinct professional dance: its BVH as
the "amateur" (a symlink OUT/bvh/NAME_pro.bvh), its own song, and the identity gt_index
(OUT/NAME_pro.gt_index.npy, float64 0 … frames−1). `eval` over it then scores a professional dance
enhanced with its own song against itself (the paper's Fig. 6): TimeError is how far the path
strays from the identity, PoseError how far the output moves from the dance.
Pure Python (no numpy on the dev VM):
  scripts/experiments/professional_manifest.py ../shared/data/amateur_val/manifest.json OUT
  build/release/bin/eval --manifest OUT/manifest.json --amateur-dir OUT/bvh --model data/models
"""
import json
import os
import re
import struct
import sys


def write_npy(path, values):
    header = "{'descr': '<f8', 'fortran_order': False, 'shape': (%d,), }" % len(values)
    header += " " * (63 - (10 + len(header)) % 64) + "\n"  # the data start 64-byte aligned
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
        f.write(struct.pack("<%dd" % len(values), *values))


def main(manifest_path, out):
    manifest = json.load(open(manifest_path))
    base = os.path.dirname(os.path.abspath(manifest_path))
    os.makedirs(os.path.join(out, "bvh"), exist_ok=True)
    items, seen = [], set()
    for item in manifest["items"]:
        if item["professional"] in seen:
            continue
        seen.add(item["professional"])
        name = item["professional"] + "_pro"
        bvh = os.path.normpath(os.path.join(base, item["professional_bvh"]))
        frames = int(re.search(r"Frames:\s*(\d+)", open(bvh).read()).group(1))
        link = os.path.join(out, "bvh", name + ".bvh")
        if os.path.lexists(link):
            os.remove(link)
        os.symlink(bvh, link)
        gt = os.path.abspath(os.path.join(out, name + ".gt_index.npy"))
        write_npy(gt, [float(i) for i in range(frames)])
        items.append(dict(item, name=name, k=1, bvh=name + ".bvh", frames=frames, gt_index=gt,
                          professional_bvh=bvh,
                          song_file=os.path.normpath(os.path.join(base, item["song_file"]))))
    manifest["items"] = items
    json.dump(manifest, open(os.path.join(out, "manifest.json"), "w"))
    print("%s: %d professional dances" % (os.path.join(out, "manifest.json"), len(items)))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: professional_manifest.py MANIFEST OUT")
    main(sys.argv[1], sys.argv[2])
