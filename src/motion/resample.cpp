// Frame-rate conversion and retiming: slerp along the shorter arc, root and translations linear.
#include "dancepro/motion/resample.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::motion {

Motion retime(const Motion& motion, std::span<const double> source_frames) {
  if (motion.frames < 1) throw Error("retime: the motion has no frame");
  Motion out;
  out.skeleton = motion.skeleton;
  out.fps = motion.fps;
  out.frames = static_cast<int>(source_frames.size());
  out.rotations.resize(source_frames.size() * static_cast<std::size_t>(motion.joint_count()));
  out.root_positions.resize(source_frames.size());
  if (!motion.translations.empty()) out.translations.resize(out.rotations.size());
  const double last = motion.frames - 1;
  for (int i = 0; i < out.frames; ++i) {
    if (!std::isfinite(source_frames[i])) throw Error("retime: source frame " + std::to_string(i) + " is not finite");
    const double s = std::clamp(source_frames[i], 0.0, last);
    // 1e-9 absorbs the rounding of products such as i · (fps_in / fps_out), so that a frame that
    // is meant to be whole is copied.
    const int a = std::min(static_cast<int>(std::floor(s + 1e-9)), motion.frames - 1);
    const double w = std::max(0.0, s - a);
    const int b = std::min(a + 1, motion.frames - 1);
    if (w < 1e-9 || a == b) {
      std::copy_n(motion.frame(a).begin(), motion.joint_count(), out.frame(i).begin());
      out.root_positions[i] = motion.root_positions[a];
      if (!motion.translations.empty())
        std::copy_n(motion.offsets(a).begin(), motion.joint_count(), out.translations.begin() + out.index(i, 0));
      continue;
    }
    for (int j = 0; j < motion.joint_count(); ++j) {
      // Eigen's slerp takes the shorter arc (it negates one end when their dot is negative).
      out.rotation(i, j) = motion.rotation(a, j).slerp(w, motion.rotation(b, j)).normalized();
    }
    out.root_positions[i] = (1 - w) * motion.root_positions[a] + w * motion.root_positions[b];
    if (!out.translations.empty()) {
      for (int j = 0; j < motion.joint_count(); ++j)
        out.translations[out.index(i, j)] = (1 - w) * motion.offsets(a)[j] + w * motion.offsets(b)[j];
    }
  }
  return out;
}

double resample_step(double from_fps, double to_fps) {
  if (!(to_fps > 0) || !std::isfinite(to_fps) || !(from_fps > 0) || !std::isfinite(from_fps)) {
    throw Error("resample: the frame rates must be positive, got " + std::to_string(from_fps) + " and " +
                std::to_string(to_fps));
  }
  // Snapped to n or 1/n when within 1e-4 of it: BVH files print Frame Time with 6 decimals
  // (0.016667 s is 59.9988 fps), and 59.9988 → 60 must copy frames.
  double step = from_fps / to_fps;
  if (std::abs(step - std::round(step)) < 1e-4 * step) {
    step = std::round(step);
  } else if (std::abs(1 / step - std::round(1 / step)) < 1e-4 / step) {
    step = 1 / std::round(1 / step);
  }
  return step;
}

Motion resample(const Motion& motion, double fps) {
  const double step = resample_step(motion.fps, fps);
  if (motion.frames < 1) throw Error("resample: the motion has no frame");
  // 1e-9 absorbs the rounding of rates such as 119.88 / 59.94 so that the last frame survives.
  const int frames = static_cast<int>(std::floor((motion.frames - 1) / step + 1e-9)) + 1;
  std::vector<double> source(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) source[i] = i * step;
  Motion out = retime(motion, source);
  out.fps = fps;
  return out;
}

}  // namespace dancepro::motion
