# Sourced by the scripts that run on the GPU machine. What travels there is at most 64 MiB a
# call, so the vendored headers (scripts/vendor-headers.sh: 12 MB, 1.3 MB packed) and the
# training caches (scripts/pack-cache.sh: 59 MB, 43 MB packed) travel as .device/*.tar.xz; this
# unpacks whichever came (each call, so that a newly sent archive always wins) and checks that
# the headers are there.
for archive in .device/headers.tar.xz .device/cache.tar.xz; do
  if [[ -f $archive ]]; then
    tar -xJf "$archive" -C .device
  fi
done
[[ -d .device/include/Eigen && -d .device/googletest ]] ||
  { echo "error: .device/ has no vendored headers: run scripts/vendor-headers.sh here and carry .device/headers.tar.xz" >&2; exit 2; }
