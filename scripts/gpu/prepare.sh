#!/usr/bin/env bash
# HERE (the CPU machine), once before the GPU training calls (docs/training.md §3–4): makes what
# those calls carry, under .device/ (ignored), and says how much travels with them.
#   .device/headers.tar.xz   the vendored headers (scripts/vendor-headers.sh)
#   .device/cache.tar        the train cache (the train split's 980 dances × 4 amateur copies as
#                            recipes, 8-bit directions) and the val cache (the authors' 80 val
#                            copies, 16-bit), as scripts/pack-cache.sh packs them
# Each step is skipped when its output exists (delete it to redo it). Needs the release build's
# augment and make-cache and the full AIST++ export (README "Data").
# Usage: scripts/gpu/prepare.sh [FULL_DATA_DIR] [BIN_DIR]
#   FULL_DATA_DIR  default build/data/aistpp-full; BIN_DIR default build/release/bin
set -euo pipefail
cd "$(dirname "$0")/../.."
full=${1:-build/data/aistpp-full}
bin=${2:-build/release/bin}
shared=../shared
work=build/train-data
for tool in augment make-cache; do
  [[ -x $bin/$tool ]] || { echo "error: $bin/$tool: missing (cmake --build --preset release --target $tool)" >&2; exit 2; }
done

[[ -f .device/headers.tar.xz ]] || scripts/vendor-headers.sh

if [[ ! -f .device/cache/train.safetensors ]]; then
  [[ -d $full/bvh && -d $full/music ]] ||
    { echo "error: $full: no bvh/ and music/ (the full AIST++ export, README \"Data\")" >&2; exit 2; }
  if [[ ! -f $work/amateur_train/manifest.json ]]; then
    "$bin/augment" --split "$shared/data/aistpp/splits/train.txt" --bvh-dir "$full/bvh" --music-dir "$full/music" \
      --out "$work/amateur_train" --copies 4 --no-progress
  fi
  mkdir -p .device/cache
  "$bin/make-cache" --manifest "$work/amateur_train/manifest.json" --store recipes --bits 8 \
    --out .device/cache/train.safetensors
fi
if [[ ! -f .device/cache/val.safetensors ]]; then
  mkdir -p "$work/amateur_val"
  tar -xJf "$shared/data/amateur_val/bvh.tar.xz" -C "$work/amateur_val"
  "$bin/make-cache" --manifest "$shared/data/amateur_val/manifest.json" --amateur-dir "$work/amateur_val" \
    --store directions --bits 16 --out .device/cache/val.safetensors
fi
[[ -f .device/cache.tar && .device/cache.tar -nt .device/cache/train.safetensors &&
   .device/cache.tar -nt .device/cache/val.safetensors ]] || scripts/pack-cache.sh

# What a call sends: the tracked and untracked-not-ignored files, plus what it carries.
tree=$(git ls-files -z --cached --others --exclude-standard | xargs -0 stat -c %s 2>/dev/null | awk '{ s += $1 } END { print s }')
carried=$(stat -c %s .device/headers.tar.xz .device/cache.tar | awk '{ s += $1 } END { print s }')
aligner=$(( 6 * 1024 * 1024 ))  # .device/align-model.safetensors, the enhance call's (≈ 6 MB)
limit=$(( 64 * 1024 * 1024 ))
mib() { awk -v b="$1" 'BEGIN { printf "%.1f MiB", b / 1048576 }'; }
echo "travels: working tree $(mib "$tree") + headers and caches $(mib "$carried") = $(mib $(( tree + carried ))) (align call);" \
     "+ the align model ≈ $(mib $aligner) = $(mib $(( tree + carried + aligner ))) (enhance call); limit $(mib $limit)"
(( tree + carried + aligner <= limit )) || { echo "error: the enhance call would not fit in 64 MiB" >&2; exit 3; }
