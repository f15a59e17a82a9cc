// Frame-rate conversion (e.g. a 120 fps capture for a 60 fps model, and back) and retiming (a
// motion played at other moments of itself, e.g. along a DTW path).
//
// Both sample the motion at fractional frames: frame s shows local rotations slerped between
// input frames ⌊s⌋ and ⌈s⌉ along the shorter arc (each pair hemisphere-aligned first, so
// antipodal neighbours never shrink the blend the way the authors' component-wise lerp does,
// DESIGN §5.3 step 7) and the root position (and any joint translations) interpolated linearly;
// a whole s copies its frame exactly.
//
// resample: output frame i shows time i / fps of the input, i.e. input frame s = i · fps_in /
// fps_out. The output spans the same time: ⌊(T − 1) · fps_out / fps_in⌋ + 1 frames, so frame 0 is
// the first input frame and no output frame lies past the last one. Rates that divide evenly copy
// frames exactly (120 → 60 keeps every second frame; 60 → 120 → 60 is the identity); a ratio
// within 1e-4 of n or 1/n counts as even, since BVH files print the frame time rounded (Frame Time
// 0.016667 is 59.9988 fps, which resamples to 60 by copying). Going down there is no low-pass
// filter: mocap at 120 fps has no content that aliases at 60.
#pragma once

#include <span>

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

// Throws dancepro::Error unless `fps` > 0 and the motion has at least one frame.
Motion resample(const Motion& motion, double fps);

// Input frames per output frame when resampling from `from_fps` to `to_fps`: the ratio, snapped
// to n or 1/n as above (output frame i is input frame i · step). Both rates must be positive.
double resample_step(double from_fps, double to_fps);

// One output frame per entry of `source_frames`: output frame i is input frame source_frames[i]
// (fractional, clamped to [0, T − 1]), sampled as above; fps and skeleton are the input's.
// Throws dancepro::Error for a motion without frames or a non-finite source frame.
Motion retime(const Motion& motion, std::span<const double> source_frames);

}  // namespace dancepro::motion
