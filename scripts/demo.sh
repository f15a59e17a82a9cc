#!/usr/bin/env bash
# The main job on the shipped sample (data/samples): enhance the dance with its song, then make
# amateur copies of it (the paper's augmentation), enhance those, and measure how much closer to
# the professional original they came. Outputs go to build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DANCEPRO_BIN:-build/release/bin}
out=build/demo
dance=data/samples/gHO_sBM_cAll_d20_mHO5_ch02.bvh
song=data/samples/mHO5.mp3
mkdir -p "$out"

echo "== enhance: the dance aligned to its song, its amplitude restored, on its own skeleton"
"$bin/enhance" --dance "$dance" --music "$song" --out "$out/enhanced.bvh" \
  --alignment-out "$out/enhanced.alignment.npy" --report "$out/enhanced.report.json" --plot "$out/enhanced.affinity.svg"

echo "== augment: 4 amateur copies with their ground-truth alignment"
basename "$dance" .bvh > "$out/split.txt"
"$bin/augment" --split "$out/split.txt" --bvh-dir data/samples --music-dir data/samples \
  --out "$out/amateur" --copies 4 --seed 1

echo "== enhance the copies (the models are loaded once)"
"$bin/enhance" --input "$out/amateur" --music-dir data/samples --out "$out/enhanced-copies" --jobs 2

echo "== eval: the copies untouched and enhanced, against the professional dance"
"$bin/eval" --amateur-dir "$out/amateur" --manifest "$out/amateur/manifest.json" --pred "$out/enhanced-copies"

echo
echo "files: $out/enhanced.bvh (open it in Blender), $out/enhanced.report.json, $out/enhanced.affinity.svg"
