#!/usr/bin/env bash
# Packs the training caches (.device/cache/{train,val}.safetensors, docs/training.md §3) into
# .device/cache.tar.xz for the GPU machine: 59 MB become 43 MB, so that they travel in one call
# with the sources and the shipped models (at most 64 MiB a call). scripts/gpu/unpack.sh
# unpacks them there. Usage: scripts/pack-cache.sh
set -euo pipefail
cd "$(dirname "$0")/.."
for f in .device/cache/train.safetensors .device/cache/val.safetensors; do
  [[ -f $f ]] || { echo "error: $f: missing (make-cache, docs/training.md §3)" >&2; exit 2; }
done
tar -cf - -C .device cache/train.safetensors cache/val.safetensors | xz -T0 -6 > .device/cache.tar.xz.tmp
mv .device/cache.tar.xz.tmp .device/cache.tar.xz
du -h .device/cache.tar.xz
