#!/usr/bin/env python3
"""Baseline for bench_bvh_parse: a RE-CREATION of how the authors' loader reads BVH files.

This is not the authors' code. It re-creates the approach of utils/BVH.py `load()` in
zhouqiu/DanceProfessionalization (DESIGN §7 baseline: 40 files, 18.7 MB in 0.65 s on one core),
so that the C++ reader can be compared with it in the same run: the file is read line by line,
each hierarchy line is matched with regular expressions, every frame line is split on spaces and
converted with float() into a numpy row, positions and rotations are stored per joint, and at the
end the Euler angles (degrees) become quaternions in one vectorised numpy step. Like the original
it assumes the AIST++ layout (root 6 channels, others 3, one rotation order). One process, one
core.

    bvh_parse_python_reference.py [--parse-only] [--bvh-dir DIR] INPUT...

INPUT: .bvh files, folders of them, or split lists (.txt, one dance name a line). --parse-only
skips the Euler-to-quaternion step (the C++ reader does not convert either).
"""
import argparse
import os
import re
import sys
import time

import numpy as np

ROOT = re.compile(r"\s*ROOT\s+(\w+)")
JOINT = re.compile(r"\s*JOINT\s+(\w+)")
OFFSET = re.compile(r"\s*OFFSET\s+(\S+)\s+(\S+)\s+(\S+)")
CHANNELS = re.compile(r"\s*CHANNELS\s+(\d+)(.*)")
FRAMES = re.compile(r"\s*Frames:\s+(\d+)")
FRAME_TIME = re.compile(r"\s*Frame Time:\s+(\S+)")
AXIS = {"Xrotation": 0, "Yrotation": 1, "Zrotation": 2}


def axis_quaternions(angles, axis):
    """Unit quaternions (w, x, y, z) of rotations by `angles` (radians) about one axis."""
    q = np.zeros(angles.shape + (4,))
    q[..., 0] = np.cos(angles / 2)
    q[..., 1 + axis] = np.sin(angles / 2)
    return q


def multiply(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def load(path, parse_only):
    names, parents, offsets = [], [], []
    order = None
    active = -1
    end_site = False
    positions = rotations = None
    frame = 0
    with open(path) as f:
        for line in f:
            if "HIERARCHY" in line or "MOTION" in line:
                continue
            match = ROOT.match(line) or JOINT.match(line)
            if match:
                names.append(match.group(1))
                parents.append(active)
                offsets.append([0.0, 0.0, 0.0])
                active = len(names) - 1
                continue
            if "End Site" in line:
                end_site = True
                continue
            if "{" in line:
                continue
            if "}" in line:
                if end_site:
                    end_site = False
                else:
                    active = parents[active]
                continue
            match = OFFSET.match(line)
            if match:
                if not end_site:
                    offsets[active] = [float(v) for v in match.groups()]
                continue
            match = CHANNELS.match(line)
            if match:
                if order is None:
                    rotation_names = [c for c in match.group(2).split() if c in AXIS]
                    order = [AXIS[c] for c in rotation_names]
                continue
            match = FRAMES.match(line)
            if match:
                count = int(match.group(1))
                positions = np.repeat(np.array(offsets)[np.newaxis], count, axis=0)
                rotations = np.zeros((count, len(names), 3))
                continue
            match = FRAME_TIME.match(line)
            if match:
                frame_time = float(match.group(1))
                continue
            values = np.array(list(map(float, line.strip().split(" "))))
            positions[frame, 0] = values[0:3]
            rotations[frame] = values[3:].reshape(len(names), 3)
            frame += 1
    if not parse_only:
        radians = np.radians(rotations)
        quaternions = axis_quaternions(radians[..., 0], order[0])
        for i in (1, 2):
            quaternions = multiply(quaternions, axis_quaternions(radians[..., i], order[i]))
        rotations = quaternions
    return names, parents, positions, rotations, frame_time, frame


def expand(inputs, bvh_dir):
    for item in inputs:
        if os.path.isdir(item):
            yield from sorted(os.path.join(item, n) for n in os.listdir(item) if n.endswith(".bvh"))
        elif item.endswith(".txt"):
            with open(item) as names:
                yield from (os.path.join(bvh_dir, n.strip() + ".bvh") for n in names if n.strip())
        else:
            yield item


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+")
    parser.add_argument("--bvh-dir", default=".")
    parser.add_argument("--parse-only", action="store_true")
    args = parser.parse_args()
    paths = list(expand(args.inputs, args.bvh_dir))
    start = time.perf_counter()
    frames = sum(load(p, args.parse_only)[5] for p in paths)
    seconds = time.perf_counter() - start
    megabytes = sum(os.path.getsize(p) for p in paths) / 1e6
    print(f"{len(paths)} files, {megabytes:.1f} MB, {frames} frames, 1 thread: "
          f"{seconds:.3f} s, {megabytes / seconds:.0f} MB/s")


if __name__ == "__main__":
    sys.exit(main())
