#!/usr/bin/env bash
# Benchmarks of `enhance`, run by hand (never in CI); results go to bench/RESULTS.md (issue 14).
#   bench/enhance.sh one      the longest train dance (2,878 frames, 48 s song), files to the written
#                             BVH, RUNS (5) times: min/median/max of the stages its reports give.
#                             DEVICE=cuda (the GPU machine), THREADS, DANCE and SONG (a WAV there:
#                             that build has no MP3 decoder) override the defaults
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
    dance=${DANCE:-build/data/aistpp-full/bvh/gJB_sFM_cAll_d07_mJB0_ch01.bvh}
    song=${SONG:-build/data/aistpp-full/music/mJB0.mp3}
    [[ -f $dance && -f $song ]] || { echo "error: $dance: export the full set first (README, Data)" >&2; exit 2; }
    command=("$bin/enhance" --dance "$dance" --music "$song" --out "$out/one.bvh" --threads "${THREADS:-2}"
             --device "${DEVICE:-cpu}")
    echo "${command[*]} --report $out/one-N.json  (${RUNS:-5} runs)"
    rm -f "$out"/one-*.json
    for ((run = 1; run <= ${RUNS:-5}; ++run)); do
      "${command[@]}" --report "$out/one-$run.json" >/dev/null
    done
    python3 - "$out"/one-*.json <<'PY'
import json, statistics, sys
reports = [json.load(open(f)) for f in sys.argv[1:]]
def line(name, values):
    ms = sorted(1000 * v for v in values)
    print(f"  {name:<44} {ms[0]:8.1f} {statistics.median(ms):8.1f} {ms[-1]:8.1f}")
print(f"  {'stage (ms over %d runs)' % len(reports):<44} {'min':>8} {'median':>8} {'max':>8}")
for i, stage in enumerate(reports[0]["timings_s"]["stages"]):
    line(stage["stage"], [r["timings_s"]["stages"][i]["seconds"] for r in reports])
line("total (process start, model loading excluded)", [r["timings_s"]["total"] for r in reports])
PY
    rm -f "$out"/one-*.json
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
