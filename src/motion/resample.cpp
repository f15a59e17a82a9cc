// Frame-rate conversion: slerp along the shorter arc, root linear.
#include "dancepro/motion/resample.hpp"

#include <algorithm>
#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::motion {

Motion resample(const Motion& motion, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw Error("resample: the frame rate must be positive, got " + std::to_string(fps));
  }
  if (motion.frames < 1) throw Error("resample: the motion has no frame");
  // Input frames per output frame, snapped to n or 1/n when within 1e-4 of it: BVH files print
  // Frame Time with 6 decimals (0.016667 s is 59.9988 fps), and 59.9988 → 60 must copy frames.
  double step = motion.fps / fps;
  if (std::abs(step - std::round(step)) < 1e-4 * step) {
    step = std::round(step);
  } else if (std::abs(1 / step - std::round(1 / step)) < 1e-4 / step) {
    step = 1 / std::round(1 / step);
  }
  // 1e-9 absorbs the rounding of rates such as 119.88 / 59.94 so that the last frame survives.
  const int frames = static_cast<int>(std::floor((motion.frames - 1) / step + 1e-9)) + 1;
  Motion out;
  out.skeleton = motion.skeleton;
  out.fps = fps;
  out.frames = frames;
  out.rotations.resize(static_cast<std::size_t>(frames) * motion.joint_count());
  out.root_positions.resize(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) {
    const double s = i * step;
    int a = static_cast<int>(std::floor(s + 1e-9));
    a = std::min(a, motion.frames - 1);
    const double w = std::max(0.0, s - a);
    const int b = std::min(a + 1, motion.frames - 1);
    if (w < 1e-9 || a == b) {
      std::copy_n(motion.frame(a).begin(), motion.joint_count(), out.frame(i).begin());
      out.root_positions[i] = motion.root_positions[a];
      continue;
    }
    for (int j = 0; j < motion.joint_count(); ++j) {
      // Eigen's slerp takes the shorter arc (it negates one end when their dot is negative).
      out.rotation(i, j) = motion.rotation(a, j).slerp(w, motion.rotation(b, j)).normalized();
    }
    out.root_positions[i] = (1 - w) * motion.root_positions[a] + w * motion.root_positions[b];
  }
  return out;
}

}  // namespace dancepro::motion
