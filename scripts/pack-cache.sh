#!/usr/bin/env bash
# Packs the training caches (.device/cache/{train,val}.safetensors, docs/training.md §3) into
# .device/cache.tar for the GPU machine, so that they travel with the sources, the shipped models
# and an alignment model inside the 64 MiB a call carries; scripts/gpu/unpack.sh unpacks them
# there. Each cache is compressed on its own by xz with a delta filter whose distance is the
# bytes of one frame of professional directions (20 bones × 2 octahedral codes of 1 or 2 bytes):
# consecutive frames of a dance differ little, so the differences compress far better than the
# codes (train 51 → 27 MB, val 7.2 → 4.8 MB, against 43 MB for both as one plain tar.xz).
# Usage: scripts/pack-cache.sh
set -euo pipefail
cd "$(dirname "$0")/.."
for f in .device/cache/train.safetensors .device/cache/val.safetensors; do
  [[ -f $f ]] || { echo "error: $f: missing (make-cache, docs/training.md §3)" >&2; exit 2; }
done
# Bytes per frame of the professional directions, from the safetensors header (dtype I8 or I16).
frame_bytes() {
  python3 - "$1" <<'PY'
import json, struct, sys
with open(sys.argv[1], "rb") as f:
    header = json.loads(f.read(struct.unpack("<Q", f.read(8))[0]))
t = header["professional.directions"]
size = {"I8": 1, "U8": 1, "I16": 2, "U16": 2}[t["dtype"]]
print(size * t["shape"][1] * t["shape"][2])
PY
}
staging=.device/cache-pack
rm -rf "$staging" && mkdir -p "$staging/cache"
for name in train val; do
  xz -T0 -c --delta=dist="$(frame_bytes ".device/cache/$name.safetensors")" --lzma2=preset=6 \
    ".device/cache/$name.safetensors" > "$staging/cache/$name.safetensors.xz"
done
tar -cf .device/cache.tar.tmp -C "$staging" cache/train.safetensors.xz cache/val.safetensors.xz
mv .device/cache.tar.tmp .device/cache.tar
rm -rf "$staging" .device/cache.tar.xz  # the older one-stream archive, if any
du -h .device/cache.tar
