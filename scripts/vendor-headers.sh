#!/usr/bin/env bash
# Copies the pinned header-only dependencies (Debian 12's Eigen 3.4, nlohmann-json 3.11, CLI11 2.1)
# and GoogleTest's sources into .device/ (ignored), so that the GPU machine — which has other or
# no copies — builds against exactly what the CPU build uses (DESIGN §8), and packs them into
# .device/headers.tar.xz (1.3 MB). Run here, then name `.device/headers.tar.xz` (or `.device`)
# in the device run's `carry`; the GPU scripts unpack it there. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
dest=.device/include
mkdir -p "$dest"
rm -rf "$dest"/{Eigen,nlohmann,CLI} .device/googletest
cp -a /usr/include/eigen3/Eigen /usr/include/nlohmann /usr/include/CLI "$dest/"
cp -a /usr/src/googletest .device/googletest
tar -cJf .device/headers.tar.xz -C .device include googletest
du -sh .device/include .device/googletest .device/headers.tar.xz
