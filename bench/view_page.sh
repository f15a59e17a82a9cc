#!/usr/bin/env bash
# The size of a `view` page for an 80-second dance with its song, and how long it takes to open
# (bench/RESULTS.md, issue 17: ≤ 5 MB and under a second). Run by hand from the checkout's root
# after building `view`:
#
#   bench/view_page.sh [BUILD_DIR=build/release] [RUNS=10]
#
# The shared data has no 80-second dance or song, so the script makes them: the val split's
# _ch01 dances one after another, cut at 4,800 frames (80 s at 60 fps; a BVH's MOTION lines can
# be joined because every AIST++ file has the same hierarchy), and two val songs joined into an
# 80-second 320 kb/s stereo MP3 like the AIST++ songs (bench/view_long_song.py, libsndfile).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
runs=${2:-10}
shared=../shared/data/aistpp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

frames=4800
first=""
for name in $(grep '_ch01$' "$shared/splits/val.txt"); do
  bvh="$shared/bvh/$name.bvh"
  if [[ -z $first ]]; then
    first=$bvh
    sed -n '1,/^Frame Time:/p' "$bvh" | sed "s/^Frames:.*/Frames: $frames/" >"$work/dance80.bvh"
  fi
  sed '1,/^Frame Time:/d' "$bvh" >>"$work/motion.txt"
done
head -n "$frames" "$work/motion.txt" >>"$work/dance80.bvh"
python3 bench/view_long_song.py "$work/song80.mp3" 80 "$shared/music/mBR0.mp3" "$shared/music/mLH4.mp3"

echo "inputs: $(grep -c . "$work/motion.txt") frames available, dance80.bvh $(stat -c %s "$work/dance80.bvh") bytes," \
     "song80.mp3 $(stat -c %s "$work/song80.mp3") bytes"
for variant in "auto" "original" "compare"; do
  args=(--dance "$work/dance80.bvh" --music "$work/song80.mp3" --out "$work/$variant.html")
  case $variant in
    original) args+=(--song-format original) ;;
    compare) args+=(--compare "$work/dance80.bvh") ;;
  esac
  "$build/bin/view" "${args[@]}"
done
# The floor: a page that draws one canvas frame as soon as its script runs, so that what the
# browser itself costs on this machine (a fresh process, its first navigation) is known.
cat >"$work/baseline.html" <<'EOF'
<!doctype html><html><head><meta charset="utf-8"><title>baseline</title></head><body>
<canvas id="c" width="800" height="400"></canvas>
<script>
document.getElementById('c').getContext('2d').fillRect(10, 10, 100, 100);
window.danceproView = { ready: Promise.resolve({ firstFrameMs: performance.now() }) };
</script></body></html>
EOF
if command -v chromium >/dev/null && command -v node >/dev/null; then
  for page in baseline auto original compare; do
    echo "open time of $page.html ($runs runs):"
    node bench/view_open_time.mjs "$work/$page.html" "$runs" | tail -2
  done
fi
