#!/usr/bin/env bash
# ON THE GPU MACHINE (DESIGN §8): builds the training tools with the CUDA preset
# (scripts/build-cuda.sh) and trains both stages from the caches in .device/cache/, each call
# time-boxed so that it ends cleanly with a checkpoint; the next call resumes where it stopped.
#
# Here first (docs/training.md has the full commands):
#   scripts/vendor-headers.sh
#   build/train/bin/make-cache --manifest <augment output>/manifest.json ... --store recipes \
#       --out .device/cache/train.safetensors          # ~50 MiB: the whole train split
#   build/train/bin/make-cache --manifest ../shared/data/amateur_val/manifest.json ... \
#       --store directions --bits 16 --out .device/cache/val.safetensors
#   scripts/pack-cache.sh                   # .device/cache.tar.xz, 43 MB
# then carry `.device/headers.tar.xz` and `.device/cache.tar.xz` (≈ 58 MB with the sources and
# the shipped models, under the 64 MiB a call) and run there, one call each:
#   scripts/gpu/train.sh bench              # training throughput, batch 64 × 3,000 frames
#   scripts/gpu/train.sh align [BUDGET_S]   # start or resume .device/runs/align
#   scripts/gpu/train.sh enhance [BUDGET_S] # start or resume .device/runs/enhance (fine-tuning
#                                           # on the align run's model.safetensors)
# BUDGET_S (default 540) is the whole call, build included: training gets what the build and
# loading leave, minus a margin for the last validation and checkpoint. Runs live in
# .device/runs/ (ignored; kept while the machine stays warm). When $OUT is set, each call copies
# the run's config.yaml, metrics.csv and model.safetensors there (and last.ckpt with KEEP_CKPT=1,
# to carry back to a fresh machine). Extra key=value arguments after BUDGET_S go to the tool.
set -euo pipefail
cd "$(dirname "$0")/../.."
started=$SECONDS
what=${1:-}
budget=${2:-540}
shift $(( $# >= 2 ? 2 : $# ))
margin=75  # the last validation, the checkpoints, the copy to $OUT

case $what in
  bench) targets=(bench_training_torch) ;;
  align) targets=(train-align) ;;
  enhance) targets=(train-enhance) ;;
  *) echo "usage: scripts/gpu/train.sh bench|align|enhance [BUDGET_S] [key=value ...]" >&2; exit 2 ;;
esac
scripts/build-cuda.sh "${targets[@]}"
bin=build/cuda/bin
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader || true

if [[ $what == bench ]]; then
  # frames/s per stage: forward + backward + Adam step of the authors' networks, bf16 autocast,
  # then float32; batch assembly (make_batch) from the train cache timed separately.
  for precision in bf16 fp32; do
    "$bin/bench_training_torch" --device cuda --batch 64 --frames 3000 --steps 20 --warmup 3 \
      --precision "$precision" ${DANCEPRO_CACHE:+--cache "$DANCEPRO_CACHE"}
  done
  exit 0
fi

[[ -f .device/cache/train.safetensors && -f .device/cache/val.safetensors ]] ||
  { echo "error: .device/cache/{train,val}.safetensors are missing (make-cache, here)" >&2; exit 2; }
run=.device/runs/$what
left=$(( budget - (SECONDS - started) - margin ))
(( left > 30 )) || { echo "error: no time left to train (build took $((SECONDS - started)) s)" >&2; exit 3; }
common=(training.device=cuda "training.time_limit_s=$left" training.threads=16)
if [[ $what == enhance ]]; then
  [[ -f .device/runs/align/model.safetensors ]] ||
    { echo "error: fine-tuning needs .device/runs/align/model.safetensors (run align first)" >&2; exit 2; }
  common+=(finetune.alignment_model=.device/runs/align/model.safetensors)
fi
status=0
if [[ -f $run/config.yaml ]]; then
  "$bin/train-$what" --resume "$run" "${common[@]}" "$@" || status=$?
else
  "$bin/train-$what" --config "configs/$what.yaml" --run-dir "$run" "${common[@]}" "$@" || status=$?
fi
(( status == 75 )) && { echo "train.sh $what: stopped at the time limit; the next call resumes"; status=0; }
if [[ -n ${OUT:-} ]]; then
  mkdir -p "$OUT/$what"
  cp "$run"/{config.yaml,metrics.csv} "$OUT/$what/" 2>/dev/null || true
  [[ -f $run/model.safetensors ]] && cp "$run/model.safetensors" "$OUT/$what/"
  [[ ${KEEP_CKPT:-0} == 1 && -f $run/last.ckpt ]] && cp "$run/last.ckpt" "$OUT/$what/"
fi
echo "train.sh $what: $((SECONDS - started)) s in all, exit $status"
exit $status
