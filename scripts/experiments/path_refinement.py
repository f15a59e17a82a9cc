#!/usr/bin/env python3
"""Test-time refinements of the alignment path, scored offline (issue 15, docs/training.md §5).

Reads the per-frame alignments that `enhance --mode align` wrote for the val copies
(OUT/NAME.alignment.npy) and the ground truth (../shared/data/amateur_val/NAME.gt_index.npy), and
prints the val TimeError (DESIGN §6.2: mean |m̂(j) − m*(j)| per copy, then over copies) of
  * the path smoothed by a Gaussian of σ frames (edges held), for several σ;
  * the path's departure from the diagonal scaled by α (α = 0: the untouched input);
  * the per-copy signed mean error, i.e. how much of the error is a constant offset.
Pure Python (no numpy on the dev VM):
  enhance --input DIR --music-dir ../shared/data/aistpp/music --out OUT --mode align
  scripts/experiments/path_refinement.py OUT ../shared/data/amateur_val
"""
import ast
import glob
import math
import os
import statistics
import struct
import sys


def read_npy(path):
    data = open(path, "rb").read()
    header_length = struct.unpack("<H", data[8:10])[0]
    header = ast.literal_eval(data[10:10 + header_length].decode())
    code = {"<f8": "d", "<f4": "f", "<i8": "q", "<i4": "i"}[header["descr"]]
    body = data[10 + header_length:]
    return list(struct.unpack("<%d%s" % (len(body) // struct.calcsize(code), code), body))


def gaussian(values, sigma):
    radius = int(3 * sigma)
    weights = [math.exp(-0.5 * (k / sigma) ** 2) for k in range(-radius, radius + 1)]
    last = len(values) - 1
    return [sum(w * values[min(max(i + k - radius, 0), last)] for k, w in enumerate(weights)) / sum(weights)
            for i in range(len(values))]


def time_error(pairs):
    return statistics.mean(statistics.mean(abs(p - g) for p, g in zip(pred, truth)) for pred, truth in pairs)


def main(predicted_dir, truth_dir):
    names = sorted(os.path.basename(f)[:-len(".alignment.npy")] for f in glob.glob(f"{predicted_dir}/*.alignment.npy"))
    if not names:
        sys.exit(f"error: {predicted_dir}: no *.alignment.npy files")
    paths = {n: read_npy(f"{predicted_dir}/{n}.alignment.npy") for n in names}
    truth = {n: read_npy(f"{truth_dir}/{n}.gt_index.npy") for n in names}
    print(f"{len(names)} copies; TimeError of the path as written: {time_error((paths[n], truth[n]) for n in names):.3f}")
    for sigma in (3, 6, 10, 15, 20, 30, 45):
        smoothed = ((gaussian(paths[n], sigma), truth[n]) for n in names)
        print(f"  smoothed, sigma {sigma:2d} frames: {time_error(smoothed):.3f}")
    for alpha in (0.0, 0.5, 0.75, 1.0, 1.25, 1.5):
        scaled = (([j + alpha * (p - j) for j, p in enumerate(paths[n])], truth[n]) for n in names)
        print(f"  departure from the diagonal x {alpha:4.2f}: {time_error(scaled):.3f}")
    bias = [statistics.mean(p - g for p, g in zip(paths[n], truth[n])) for n in names]
    print(f"  mean |per-copy signed error|: {statistics.mean(abs(b) for b in bias):.2f} frames")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
