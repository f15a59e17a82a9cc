#!/usr/bin/env bash
# ON THE GPU MACHINE (DESIGN §8): the measurements that only a GPU can give, in one call that
# leaves time to train after it (docs/training.md §4, "Call 0"):
#   * `enhance --device cuda` on the longest train dance (issue 14: ≤ 100 ms, process start
#     excluded): the stages its report times, 5 runs (bench/enhance.sh one), and 3 whole processes;
#   * data-parallel training through NCCL with world size 1 against the plain run (issue 18):
#     one epoch of train-align each — plain, `--nproc 1`, plain again (two plain runs show how far
#     CUDA runs agree with each other) — their metrics.csv rows (train_loss, frames_per_s).
# Then, with BUDGET_S left over, `scripts/gpu/train.sh align` continues the shipped alignment model
# (training.init_model) for the rest of the call.
#
#   scripts/gpu/measure.sh [BUDGET_S] [key=value ...]  (default 560; key=value go to every run)
#
# Carry .device/headers.tar.xz, .device/cache.tar and .device/bench/ (the dance and its song as a
# mono 16-bit WAV: the GPU build has no MP3 decoder). Under $OUT: measure.tar.xz (the logs and
# tables) and, if training ran, align/ as train.sh leaves it. If the wheel's c10d headers do not
# build with ours, the build is redone without the backends (-DDANCEPRO_WITH_C10D_BACKENDS=OFF)
# and the NCCL runs report the refusal.
# A dry run here: BIN=build/release/bin DEVICE=cpu THREADS=2 OUT=/tmp/out scripts/gpu/measure.sh 0
#   data.max_dances=2 data.max_copies=1 data.max_val_copies=2 (DANCE/SONG default to the full set's).
set -uo pipefail
cd "$(dirname "$0")/../.."
started=$SECONDS
budget=${1:-560}
shift $(( $# >= 1 ? 1 : 0 ))
out=${OUT:-.device/out}
device=${DEVICE:-cuda}
threads=${THREADS:-16}
log() { echo "measure.sh [$(( SECONDS - started )) s]: $*"; }
checks=$out/measure
mkdir -p "$checks"

if [[ -n ${BIN:-} ]]; then
  bin=$BIN
  source scripts/gpu/unpack.sh
else
  bin=build/cuda/bin
  targets=(enhance train-align export-model)
  if ! scripts/build-cuda.sh "${targets[@]}" > "$checks/build.log" 2>&1; then
    log "the build failed; building again without c10d's backends"
    tail -40 "$checks/build.log"
    CMAKE_ARGS=-DDANCEPRO_WITH_C10D_BACKENDS=OFF scripts/build-cuda.sh "${targets[@]}" >> "$checks/build.log" 2>&1 ||
      { tail -60 "$checks/build.log"; tar -cJf "$out/measure.tar.xz" -C "$out" measure; exit 1; }
  fi
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | tee "$checks/machine.txt"
fi
log "built"

dance=${DANCE:-.device/bench/gJB_sFM_cAll_d07_mJB0_ch01.bvh}
song=${SONG:-.device/bench/mJB0.wav}
if [[ ! -f $dance && -z ${DANCE:-} ]]; then  # a dry run here: the full set's files
  dance=build/data/aistpp-full/bvh/gJB_sFM_cAll_d07_mJB0_ch01.bvh
  song=build/data/aistpp-full/music/mJB0.mp3
fi
{
  DEVICE=$device THREADS=$threads RUNS=5 DANCE=$dance SONG=$song DANCEPRO_BIN=$bin timeout 120 bench/enhance.sh one
  for run in 1 2 3; do
    begin=$(date +%s.%N)
    timeout 60 "$bin/enhance" --dance "$dance" --music "$song" --out build/bench/enhance/whole.bvh \
      --device "$device" --threads "$threads" > /dev/null
    end=$(date +%s.%N)
    python3 -c "print(f'whole process, run $run: {$end - $begin:.3f} s')"
  done
} > "$checks/enhance.txt" 2>&1
log "enhance timed"
cat "$checks/enhance.txt"

# One epoch of train-align as RUN (a fresh run folder), with the arguments given.
one_epoch() {
  local run=$1
  shift
  rm -rf ".device/runs/$run"
  mkdir -p .device/runs
  timeout 180 "$bin/train-align" "$@" --config configs/align.yaml --run-dir ".device/runs/$run" \
    "training.device=$device" "training.threads=$threads" training.epochs=1 training.dist_timeout_s=60 \
    "${extra[@]}" > "$checks/$run.log" 2>&1
  echo "$run: exit $?"
  cat ".device/runs/$run/metrics.csv" 2>/dev/null
}
extra=("$@")
{ one_epoch plain-a; one_epoch nproc-1 --nproc 1; one_epoch plain-b; } > "$checks/data-parallel.txt" 2>&1
log "data-parallel runs done"
cat "$checks/data-parallel.txt"
tar -cJf "$out/measure.tar.xz" -C "$out" measure && rm -rf "$checks"

left=$(( budget - (SECONDS - started) ))
if (( left < 150 )); then
  log "$left s left: no training in this call"
  exit 0
fi
log "training the alignment network for the remaining $left s"
BIN=$bin scripts/gpu/train.sh align "$left" training.init_model=data/models/align.safetensors "$@"
