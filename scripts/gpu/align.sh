#!/usr/bin/env bash
# ON THE GPU MACHINE (DESIGN §8): builds only what the align module's CUDA work needs — no
# LibTorch, no libsndfile/libsoxr — then runs the align tests (the CUDA ones first) and the
# batched-DTW benchmark (issue: 64 × 3,000 × 3,000 ≤ 100 ms on one H100).
#
# Here first: scripts/vendor-headers.sh, and for the golden tests
#   mkdir -p .device/shared/golden && cp -a ../shared/golden/dtw .device/shared/golden/
# then carry `.device` to the GPU machine and run there
#   scripts/gpu/align.sh            # build into build/gpu-align, test, benchmark
# The golden-file tests read ../shared, ./shared or .device/shared (the first that has
# golden/dtw); without one they are skipped and only the self-contained CUDA tests run.
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/gpu/unpack.sh

shared=""
for candidate in ../shared shared .device/shared; do
  [[ -f $candidate/golden/dtw/golden.json ]] && { shared=$(cd "$candidate" && pwd); break; }
done

build=build/gpu-align
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DDANCEPRO_WITH_SNDFILE=OFF -DDANCEPRO_WITH_SOXR=OFF -DDANCEPRO_WITH_TORCH=OFF \
  -DDANCEPRO_WITH_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DDANCEPRO_VENDOR_DIR="$PWD/.device/include" -DDANCEPRO_GTEST_SOURCE_DIR="$PWD/.device/googletest" \
  ${shared:+-DDANCEPRO_SHARED_DIR="$shared"} >/dev/null
cmake --build "$build" -j "$(nproc)" --target test_align bench_dtw_cuda bench_dtw dtw

nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader || true
status=0
"$build/bin/test_align" --gtest_filter='DtwCuda.*' || status=1
if [[ -n $shared ]]; then
  "$build/bin/test_align" --gtest_filter='-DtwCuda.*' --gtest_brief=1 || status=1
else
  echo "align: no shared/golden/dtw here: the CPU golden tests were not run"
fi

bench="$build/bin/bench_dtw_cuda"
"$bench" --batch 64 --size 3000 --reps 10 --cost-type float64 --dtype float64 || status=1
"$bench" --batch 64 --size 3000 --reps 10 --cost-type float32 --dtype float64 || status=1
"$bench" --batch 64 --size 3000 --reps 10 --cost-type float32 --dtype float32 || status=1
"$bench" --batch 64 --size 3000 --reps 10 --cost-type float32 --dtype float64 --path-matrices || status=1
"$build/bin/bench_dtw" --size 2878 --reps 20 || status=1  # the CPU kernel on this host, for reference
exit $status
