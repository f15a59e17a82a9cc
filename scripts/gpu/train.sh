#!/usr/bin/env bash
# ON THE GPU MACHINE (DESIGN §8): one time-boxed training call, from a bare machine to what the
# next call needs under $OUT. docs/training.md §4 has the two-call plan with its sizes.
#
#   scripts/gpu/train.sh align [BUDGET_S] [key=value ...]
#       builds train-align + export-model, trains .device/runs/align (configs/align.yaml, the
#       bucketed layout, validated every 2 epochs, the best model by val TimeError) until the
#       budget is spent, and puts under $OUT/align/:
#         align-model.safetensors  the best model as float16 (≈ 6 MB): what `enhance` carries
#                                  (as .device/align-model.safetensors) and what data/models ships
#         run.tar.xz               config.yaml, metrics.csv, the log
#   scripts/gpu/train.sh enhance [BUDGET_S] [key=value ...]
#       needs .device/align-model.safetensors; builds train-enhance + export-model, trains
#       .device/runs/enhance: the ground-truth stage time-boxed to half the training time (then
#       cut at the epoch it reached), then fine-tuning on the alignment network's DTW paths for the
#       rest; under $OUT/enhance/: enhance-model.safetensors (float16, ≈ 4.5 MB) and run.tar.xz.
#       Then, when at least ABLATION_MIN_S (150) seconds are left and ABLATIONS is not 0, the
#       paper's ablations at one equal reduced schedule (below) into $OUT/ablations/.
#   scripts/gpu/train.sh ablations [BUDGET_S]
#       the ablations alone (with .device/align-model.safetensors): full, W/O DTW, W/O Alignment,
#       ConvNet-only and Transformer-only DanceEnc, each E_GT epochs on the ground truth (the
#       identity for W/O Alignment) and E_FT fine-tuning epochs, one after another; E_GT = E_FT
#       from the time left and the epoch time measured (ABLATION_EPOCHS=N forces N + N). Under
#       $OUT/ablations/: models.tar.part-NN (the five float16 models, ≤ 15 MiB a part) and
#       runs.tar.xz (their configs, metrics and logs).
#   scripts/gpu/train.sh bench
#       training-step rates at 64 × 3,000 frames, and the two layouts on real batches of the cache.
#
# What travels (carry): .device/headers.tar.xz and .device/cache.tar (scripts/gpu/prepare.sh
# makes both here), and for enhance/ablations .device/align-model.safetensors. BUDGET_S (default
# 560) is this whole command, build included; every step after the build is fitted to what is
# left, so the call ends cleanly inside the device tool's 600 s. Runs live in .device/runs/; a
# call on a machine still warm from the last one continues them (--resume). Extra key=value
# arguments go to the main run and the ablations (e.g. optimiser.lr=1e-4 for the authors' rate).
set -euo pipefail
cd "$(dirname "$0")/../.."
started=$SECONDS
what=${1:-}
budget=${2:-560}
shift $(( $# >= 2 ? 2 : $# ))
margin=45            # the last validation, export, packing, the copy to $OUT
out=${OUT:-.device/out}
bin=${BIN:-build/cuda/bin}  # BIN=build/release/bin DEVICE=cpu THREADS=1: a dry run here, no CUDA build
elapsed() { echo $(( SECONDS - started )); }
left() { echo $(( budget - (SECONDS - started) - margin )); }
log() { echo "train.sh $what [$(elapsed) s]: $*"; }

case $what in
  bench) targets=(bench_training_torch) ;;
  align) targets=(train-align export-model) ;;
  enhance | ablations) targets=(train-enhance export-model) ;;
  *) echo "usage: scripts/gpu/train.sh align|enhance|ablations|bench [BUDGET_S] [key=value ...]" >&2; exit 2 ;;
esac

# The build: only the tools this call runs, and what they link (DESIGN §8: ≈ 30 s per
# translation unit that includes torch, spread over the cores).
build_started=$SECONDS
if [[ -n ${BIN:-} ]]; then
  source scripts/gpu/unpack.sh  # the caches; the tools are BIN's
else
  scripts/build-cuda.sh "${targets[@]}"
fi
log "built ${targets[*]} in $(( SECONDS - build_started )) s"
# The machine, for the log and the models' provenance notes (a dry run here has no GPU).
machine() {
  if command -v nvidia-smi >/dev/null; then
    nvidia-smi --query-gpu=name --format=csv,noheader | head -1
  else
    echo "the CPU of $(hostname) ($(nproc) cores)"
  fi
}
log "on $(machine)"

if [[ $what == bench ]]; then
  for precision in bf16 fp32; do
    "$bin/bench_training_torch" --device cuda --batch 64 --frames 3000 --steps 20 --warmup 3 --precision "$precision"
  done
  if [[ -f .device/cache/train.safetensors ]]; then
    for layout in padded bucketed; do
      "$bin/bench_training_torch" --device cuda --threads 16 --precision bf16 --cache .device/cache/train.safetensors \
        --layout "$layout" --batch 64 --frames 3000 --sample 16 --reps 3
    done
  fi
  exit 0
fi

[[ -f .device/cache/train.safetensors && -f .device/cache/val.safetensors ]] ||
  { echo "error: .device/cache/{train,val}.safetensors are missing (scripts/gpu/prepare.sh, here)" >&2; exit 2; }
aligner=.device/align-model.safetensors
if [[ $what != align && ! -f $aligner ]]; then
  echo "error: $aligner is missing: carry the align call's \$OUT/align/align-model.safetensors as it" >&2
  exit 2
fi
mkdir -p .device/runs "$out"
common=("training.device=${DEVICE:-cuda}" "training.threads=${THREADS:-16}")  # DEVICE=cpu THREADS=1: a dry run here

# Runs `train-TOOL` on RUN_DIR for at most LIMIT_S seconds: a new run from CONFIG, or --resume
# when RUN_DIR holds one. Exit 0 (schedule done) and 75 (stopped at the limit) are success.
train() {
  local tool=$1 run=$2 config=$3 limit=$4
  shift 4
  local status=0
  if [[ -f $run/config.yaml ]]; then
    "$bin/train-$tool" --resume "$run" "${common[@]}" "training.time_limit_s=$limit" "$@" || status=$?
  else
    "$bin/train-$tool" --config "$config" --run-dir "$run" "${common[@]}" "training.time_limit_s=$limit" "$@" || status=$?
  fi
  (( status == 0 || status == 75 )) || { log "train-$tool on $run failed (exit $status)"; return "$status"; }
  return 0
}

# export-model (float16, the run's config and NOTE in the metadata) to FILE.
export_model() {
  local run=$1 file=$2 note=$3
  "$bin/export-model" --run "$run" --out "$file" --note "$note"
  log "$file: $(du -h "$file" | cut -f1)"
}

# RUN's config.yaml, metrics.csv and LOG packed as FILE (≈ kB); a run stopped inside its first
# epoch has no metrics.csv yet.
pack_run() {
  local run=$1 logfile=$2 file=$3 name
  local files=()
  for name in config.yaml metrics.csv; do [[ -f $run/$name ]] && files+=("$name"); done
  tar -cJf "$file" -C "$run" "${files[@]}" -C "$PWD/$(dirname "$logfile")" "$(basename "$logfile")"
}

# The last row of RUN's metrics.csv: "epochs seconds".
last_row() { awk -F, 'NR > 1 { e = $2; s = $4 } END { print e + 0, s + 0 }' "$1/metrics.csv"; }

note_of() {
  local run=$1
  read -r epochs seconds < <(last_row "$run")
  echo "scripts/gpu/train.sh $what on $(machine), $(date -u +%F): $epochs epochs in ${seconds%.*} s of training; docs/training.md"
}

status=0
if [[ $what == align ]]; then
  run=.device/runs/align
  limit=$(left)
  (( limit > 60 )) || { echo "error: no time left to train (the build took $(elapsed) s)" >&2; exit 3; }
  # The call's departures from the authors' schedule (docs/training.md §4): as many of the 400
  # epochs as fit, validated every 2, at 3e-4 (the short-schedule rate of the shipped model).
  train align "$run" configs/align.yaml "$limit" training.validate_every=2 optimiser.lr=0.0003 "$@" 2>&1 |
    tee .device/runs/align.log || status=$?
  mkdir -p "$out/align"
  if [[ -f $run/model.safetensors ]]; then
    export_model "$run" "$out/align/align-model.safetensors" "$(note_of "$run")"
  fi
  pack_run "$run" .device/runs/align.log "$out/align/run.tar.xz"
  log "done, exit $status"
  exit "$status"
fi

# Enhancement: the ground-truth stage gets half the training time; if it stops there, its
# schedule is cut at the epoch it reached (the partial epoch is finished first) and the run
# resumes into fine-tuning for the rest of the time. The network is the shipped model's recipe
# (docs/training.md §5): the residual decoder and the professional copies; the ablations below
# stay the authors' network, as the paper's Table 2 compares them.
main_enhancement() {
  local run=.device/runs/enhance stage1 limit
  limit=$(left)
  (( limit > 90 )) || { echo "error: no time left to train (the build took $(elapsed) s)" >&2; return 3; }
  stage1=$(( limit / 2 ))
  local rc
  train enhance "$run" configs/enhance.yaml "$stage1" finetune.alignment_model="$aligner" \
    model.residual=true data.professional_copies=true training.validate_every=10 "$@" 2>&1 | tee .device/runs/enhance.log
  rc=${PIPESTATUS[0]}
  (( rc == 0 )) || return "$rc"
  local stop
  stop=$(grep -o 'stopped in [a-z]* at epoch [0-9]*, batch [0-9]*' .device/runs/enhance.log | tail -1 || true)
  if [[ $stop == "stopped in enhance"* ]]; then
    local epoch batch
    read -r epoch batch < <(echo "$stop" | sed 's/.*epoch \([0-9]*\), batch \([0-9]*\)/\1 \2/')
    local epochs=$(( epoch + (batch > 0 ? 1 : 0) ))
    (( epochs >= 1 )) || epochs=1
    log "the ground-truth stage ends at epoch $epochs; fine-tuning gets the rest"
    train enhance "$run" configs/enhance.yaml "$(left)" "training.epochs=$epochs" 2>&1 | tee -a .device/runs/enhance.log
    rc=${PIPESTATUS[0]}
  elif [[ -n $stop ]]; then  # the ground truth stage finished inside its half: fine-tuning goes on
    train enhance "$run" configs/enhance.yaml "$(left)" 2>&1 | tee -a .device/runs/enhance.log
    rc=${PIPESTATUS[0]}
  fi
  mkdir -p "$out/enhance"
  if [[ -f $run/model.safetensors ]]; then
    export_model "$run" "$out/enhance/enhance-model.safetensors" "$(note_of "$run")"
  fi
  pack_run "$run" .device/runs/enhance.log "$out/enhance/run.tar.xz"
  return "$rc"
}

# The paper's Table 2 at one equal reduced schedule, one variant after another.
ablations() {
  local available epoch_s epochs
  available=$(left)
  if [[ -n ${ABLATION_EPOCHS:-} ]]; then
    epochs=$ABLATION_EPOCHS
  else
    # Seconds per epoch: the main run's, or a guess of 3 s before any run has measured one.
    epoch_s=3
    if [[ -f .device/runs/enhance/metrics.csv ]]; then
      epoch_s=$(last_row .device/runs/enhance | awk '{ printf "%d", $1 > 0 ? $2 / $1 + 1 : 3 }')
    fi
    # Five variants, two stages each, plus ≈ 40 s per variant to load, compute paths, validate.
    epochs=$(( (available - 5 * 40) / (5 * 2 * epoch_s) ))
  fi
  if (( epochs < 1 )); then
    log "no time for the ablations ($available s left)"
    return 0
  fi
  log "ablations: $epochs + $epochs epochs each, $available s left"
  local dir=.device/runs/ablations variant
  mkdir -p "$dir" "$out/ablations"
  local -A switches=(
    [full]="model.alignment=dtw"
    [wo_dtw]="model.alignment=best_match"
    [wo_alignment]="model.alignment=none"
    [convnet_only]="model.alignment=dtw model.use_transformer=false"
    [transformer_only]="model.alignment=dtw model.use_convs=false")
  local models=()
  for variant in full wo_dtw wo_alignment convnet_only transformer_only; do
    local per=$(( $(left) ))
    (( per > 30 )) || { log "out of time before $variant"; break; }
    local extra=()
    [[ $variant != wo_alignment ]] && extra+=(finetune.alignment_model="$aligner")
    [[ $variant != wo_alignment && $variant != wo_dtw && -f .device/runs/enhance/finetune_paths.safetensors ]] &&
      extra+=(finetune.paths_file=.device/runs/enhance/finetune_paths.safetensors)
    # shellcheck disable=SC2086
    train enhance "$dir/$variant" configs/enhance.yaml "$per" "$@" ${switches[$variant]} "${extra[@]}" \
      "training.epochs=$epochs" "finetune.epochs=$epochs" "training.validate_every=$epochs" 2>&1 |
      tee "$dir/$variant.log" || log "$variant failed; the others go on"
    if [[ -f $dir/$variant/model.safetensors ]]; then
      export_model "$dir/$variant" "$dir/$variant.safetensors" "ablation $variant: $(note_of "$dir/$variant")"
      models+=("$variant.safetensors")
    fi
  done
  if ((${#models[@]})); then
    tar -cf - -C "$dir" "${models[@]}" | split -b 15m -d - "$out/ablations/models.tar.part-"
  fi
  local files
  files=$(cd "$dir" && ls -d -- */config.yaml */metrics.csv *.log 2>/dev/null || true)
  # shellcheck disable=SC2086
  [[ -n $files ]] && tar -cJf "$out/ablations/runs.tar.xz" -C "$dir" $files
  return 0
}

if [[ $what == enhance ]]; then
  main_enhancement "$@" || status=$?
  if (( status == 0 )) && [[ ${ABLATIONS:-1} != 0 ]] && (( $(left) >= ${ABLATION_MIN_S:-150} )); then
    ablations "$@" || status=$?
  fi
else
  ablations "$@" || status=$?
fi
log "done, exit $status"
exit "$status"
