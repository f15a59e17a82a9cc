# Sourced by the scripts that build on the GPU machine: makes sure the vendored headers of
# scripts/vendor-headers.sh are in .device/, unpacking .device/headers.tar.xz when only the
# archive travelled (1.3 MB instead of 12 MB: room for the training cache in the same call).
if [[ ! -d .device/include/Eigen || ! -d .device/googletest ]] && [[ -f .device/headers.tar.xz ]]; then
  tar -xJf .device/headers.tar.xz -C .device
fi
[[ -d .device/include/Eigen && -d .device/googletest ]] ||
  { echo "error: .device/ has no vendored headers: run scripts/vendor-headers.sh here and carry .device/headers.tar.xz" >&2; exit 2; }
