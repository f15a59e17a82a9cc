# Sourced by the scripts that run on the GPU machine. What travels there is at most 64 MiB a
# call, so the vendored headers (scripts/vendor-headers.sh: 12 MB, 1.3 MB packed) and the
# training caches (scripts/pack-cache.sh: 58 MB, 32 MB packed) travel packed; this unpacks
# whichever came (each call, so that a newly sent archive always wins) and checks that the
# headers are there.
if [[ -f .device/headers.tar.xz ]]; then
  tar -xJf .device/headers.tar.xz -C .device
fi
if [[ -f .device/cache.tar ]]; then  # two xz streams with their own delta filters
  tar -xf .device/cache.tar -C .device
  xz -d -f -T0 .device/cache/train.safetensors.xz .device/cache/val.safetensors.xz
elif [[ -f .device/cache.tar.xz ]]; then  # the older one-stream archive
  tar -xJf .device/cache.tar.xz -C .device
fi
[[ -d .device/include/Eigen && -d .device/googletest ]] ||
  { echo "error: .device/ has no vendored headers: run scripts/vendor-headers.sh here and carry .device/headers.tar.xz" >&2; exit 2; }
