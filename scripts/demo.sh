#!/usr/bin/env bash
# The main job on the shipped sample (data/samples): look at the dance, compute its music and
# motion features, make amateur copies of it with the paper's augmentation, and measure how far
# they are from the professional original. Outputs go to build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DANCEPRO_BIN:-build/release/bin}
out=build/demo
dance=data/samples/gHO_sBM_cAll_d20_mHO5_ch02.bvh
song=data/samples/mHO5.mp3
mkdir -p "$out"

echo "== inspect: the dance"
"$bin/inspect" "$dance" --skeleton aistpp

echo "== features: music frames aligned with motion frames (exact preset), beats, bone directions"
"$bin/features" --music "$song" --preset exact --kind db --out "$out/mHO5.db.npy"
"$bin/features" --music "$song" --preset exact --kind beats --out "$out/mHO5.beats.npy"
"$bin/features" --dance "$dance" --kind directions --out "$out/directions.npy"

echo "== augment: 4 amateur copies with their ground-truth alignment"
basename "$dance" .bvh > "$out/split.txt"
"$bin/augment" --split "$out/split.txt" --bvh-dir data/samples --music-dir data/samples \
  --out "$out/amateur" --copies 4 --seed 1

echo "== eval: the untouched amateur copies against the professional dance"
"$bin/eval" --amateur-dir "$out/amateur" --manifest "$out/amateur/manifest.json"
