// Frame-rate conversion (e.g. a 120 fps capture for a 60 fps model, and back).
//
// Output frame i shows time i / fps of the input, i.e. input frame s = i · fps_in / fps_out:
// local rotations are slerped between input frames ⌊s⌋ and ⌈s⌉ along the shorter arc (each pair
// hemisphere-aligned first, so antipodal neighbours never shrink the blend the way the authors'
// component-wise lerp does, DESIGN §5.3 step 7), and the root position is interpolated
// linearly. The output spans the same time: ⌊(T − 1) · fps_out / fps_in⌋ + 1 frames, so frame
// 0 is the first input frame and no output frame lies past the last one. Rates that divide
// evenly copy frames exactly (120 → 60 keeps every second frame; 60 → 120 → 60 is the
// identity); a ratio within 1e-4 of n or 1/n counts as even, since BVH files print the frame
// time rounded (Frame Time 0.016667 is 59.9988 fps, which resamples to 60 by copying). Going down
// there is no low-pass filter: mocap at 120 fps has no content that aliases at 60.
#pragma once

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

// Throws dancepro::Error unless `fps` > 0 and the motion has at least one frame.
Motion resample(const Motion& motion, double fps);

}  // namespace dancepro::motion
