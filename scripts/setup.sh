#!/usr/bin/env bash
# Installs every Debian 12 package dancepro needs (idempotent, non-interactive), then configures
# and builds a preset (default: release). Usage: scripts/setup.sh [PRESET]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libtorch-dev libopenblas0      # LibTorch 1.13 (CPU); OpenBLAS, else it runs on reference BLAS
  libgloo-dev                    # headers that LibTorch's ProcessGroupGloo.hpp includes
  libeigen3-dev libsndfile1-dev libsoxr-dev libfftw3-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libgtest-dev libgmock-dev
  xz-utils zlib1g-dev
  chromium                       # the browser that tests/view drives headless
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""; [[ $(id -u) -eq 0 ]] || sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake --preset "$preset"
cmake --build --preset "$preset"
