#!/usr/bin/env bash
# Benchmarks of `enhance`, run by hand (never in CI); results go to bench/RESULTS.md (issue 14).
#   bench/enhance.sh one      the longest train dance (2,878 frames, 48 s song), files to the written
#                             BVH, whole process, 2 threads; and its stages from the report
#   bench/enhance.sh batch    the 80 amateur_val copies as one batch (models loaded once): dances/s
# Needs the full set exported to build/data/aistpp-full (README, Data) for `one`. Whole-process
# timings: time the printed command with a harness of your choice (hyperfine, /usr/bin/time -v);
# this script runs it once and prints the stages the tool itself measured.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DANCEPRO_BIN:-build/release/bin}
out=build/bench/enhance
mkdir -p "$out"
case ${1:-} in
  one)
    dance=build/data/aistpp-full/bvh/gJB_sFM_cAll_d07_mJB0_ch01.bvh
    song=build/data/aistpp-full/music/mJB0.mp3
    [[ -f $dance && -f $song ]] || { echo "error: $dance: export the full set first (README, Data)" >&2; exit 2; }
    command=("$bin/enhance" --dance "$dance" --music "$song" --out "$out/one.bvh" --threads 2 --report "$out/one.json")
    echo "${command[*]}"
    "${command[@]}"
    python3 - "$out/one.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
for stage in report["timings_s"]["stages"]:
    print(f"  {stage['stage']:<40} {1000 * stage['seconds']:8.1f} ms")
print(f"  {'total (process start and model loading excluded)':<40} {1000 * report['timings_s']['total']:8.1f} ms")
PY
    ;;
  batch)
    mkdir -p "$out/amateur_val" && tar -xJf ../shared/data/amateur_val/bvh.tar.xz -C "$out/amateur_val"
    command=("$bin/enhance" --input "$out/amateur_val" --music-dir ../shared/data/aistpp/music --out "$out/batch"
             --jobs 2 --threads 2)
    echo "${command[*]}"
    start=$(date +%s.%N)
    "${command[@]}" | tail -1
    end=$(date +%s.%N)
    python3 -c "print(f'80 dances in {$end - $start:.2f} s: {80 / ($end - $start):.1f} dances/s')"
    ;;
  *) echo "usage: bench/enhance.sh one|batch" >&2; exit 2 ;;
esac
