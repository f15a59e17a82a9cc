#!/usr/bin/env bash
# Builds the CUDA variant ON THE GPU MACHINE (DESIGN §8): LibTorch from the PyTorch 2.11 wheel,
# CUDA 13, sm_90, no libsndfile/libsoxr there, header-only libraries from .device/include
# (scripts/vendor-headers.sh, carried). Usage: scripts/build-cuda.sh [TARGET ...]; CMAKE_ARGS adds
# configure options (e.g. -DDANCEPRO_WITH_C10D_BACKENDS=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/gpu/unpack.sh
export TORCH_CUDA_ARCH_LIST=${TORCH_CUDA_ARCH_LIST:-9.0}
torch_prefix=$(python3 -c 'import torch.utils; print(torch.utils.cmake_prefix_path)')
cmake --preset cuda -DCMAKE_PREFIX_PATH="$torch_prefix" \
  -DDANCEPRO_GTEST_SOURCE_DIR="$PWD/.device/googletest" ${CMAKE_ARGS:-} >/dev/null
if (($#)); then
  cmake --build --preset cuda -j "$(nproc)" --target "$@"
else
  cmake --build --preset cuda -j "$(nproc)"
fi
