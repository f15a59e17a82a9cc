#!/usr/bin/env bash
# Writes the seed corpus of fuzz_bvh_parser into OUT_DIR (under the build tree, never the
# repository): small real files and pieces of them, from ../shared and the amateur archive.
#   fuzz/make-bvh-seed-corpus.sh build/fuzz/bvh-seeds [SHARED_DIR]
set -euo pipefail
out=${1:?usage: make-bvh-seed-corpus.sh OUT_DIR [SHARED_DIR]}
shared=${2:-$(dirname "$0")/../../shared}
mkdir -p "$out"
real="$shared/data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh"

# A real file cut to its first N frames, with "Frames:" fixed up so that it is valid.
head_frames() {  # FILE N
  awk -v n="$2" '/^Frames:/ { print "Frames: " n; next }
                 motion >= 1 { if (motion > n) exit; motion++ }
                 /^Frame Time:/ { motion = 1 } { print }' "$1"
}
head_frames "$real" 3 > "$out/aistpp-3-frames.bvh"
head_frames "$real" 0 > "$out/aistpp-0-frames.bvh"
sed 's/$/\r/' "$out/aistpp-3-frames.bvh" > "$out/aistpp-3-frames-crlf.bvh"
printf '%s' "$(cat "$out/aistpp-3-frames.bvh")" > "$out/aistpp-no-final-newline.bvh"
head -c 2000 "$real" > "$out/aistpp-truncated-hierarchy.bvh"
head -c 12000 "$real" > "$out/aistpp-truncated-motion.bvh"
tar -xJOf "$shared/data/amateur_val/bvh.tar.xz" gBR_sBM_cAll_d04_mBR0_ch01_1.bvh > "$out/amateur.tmp"
head_frames "$out/amateur.tmp" 2 > "$out/amateur-2-frames.bvh"
rm "$out/amateur.tmp"

# Every Euler order, positions after rotations, exponents, two roots, a joint without channels.
cat > "$out/orders.bvh" <<'BVH'
HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Zrotation Xposition Yrotation Yposition Xrotation Zposition
	JOINT A
	{
		OFFSET 0 1e-3 0
		CHANNELS 3 Xrotation Zrotation Yrotation
		End Site
		{
			OFFSET 0 1 0
		}
	}
	JOINT B
	{
		OFFSET +1.5 -2.5E+1 .5
		CHANNELS 3 Yrotation Xrotation Zrotation
		JOINT C
		{
			OFFSET 0 0 0
			CHANNELS 0
			End Site
			{
				OFFSET 0 0 1
			}
		}
	}
}
ROOT Prop
{
	OFFSET 1 2 3
	CHANNELS 1 Yposition
}
MOTION
Frames: 2
Frame Time: 0.0333333
1 2 3 4 5 6 7 8 9 10 11 12 13
-1e2 2.5e-3 3 4 5 6 7 8 9 10 11 12 1.0e+1
BVH
ls -la "$out"
