#include "dancepro/pipeline/canonical_track.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "dancepro/eval/beat_align.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/resample.hpp"

namespace dancepro::pipeline {

namespace {
constexpr auto kJoints = static_cast<std::size_t>(motion::kCanonicalJointCount);
}

CanonicalTrack canonical_track(const motion::Motion& motion, const motion::CanonicalJoints& canonical) {
  return canonical_track(motion::global_positions(motion), motion.joint_count(), canonical, motion.fps);
}

CanonicalTrack canonical_track(std::span<const Eigen::Vector3d> positions, int joint_count,
                               const motion::CanonicalJoints& canonical, double fps) {
  if (joint_count < 1 || positions.size() % static_cast<std::size_t>(joint_count) != 0)
    throw Error("feedback: " + std::to_string(positions.size()) + " positions are not whole frames of " +
                std::to_string(joint_count) + " joints");
  CanonicalTrack track;
  track.fps = fps;
  track.frames = static_cast<int>(positions.size() / static_cast<std::size_t>(joint_count));
  track.positions = motion::select_canonical(positions, joint_count, canonical);
  return track;
}

CanonicalTrack track_at_frames(const CanonicalTrack& track, std::span<const double> frames) {
  if (track.frames < 1) throw Error("feedback: the dance has no frame");
  CanonicalTrack out;
  out.fps = track.fps;
  out.frames = static_cast<int>(frames.size());
  out.positions.resize(frames.size() * kJoints);
  const double last = track.frames - 1;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!std::isfinite(frames[i])) throw Error("feedback: frame " + std::to_string(i) + " is not finite");
    const double s = std::clamp(frames[i], 0.0, last);
    // As motion::retime: 1e-9 absorbs the rounding of products meant to be whole frames.
    const int a = std::min(static_cast<int>(std::floor(s + 1e-9)), track.frames - 1);
    const int b = std::min(a + 1, track.frames - 1);
    const double w = std::max(0.0, s - a);
    for (int c = 0; c < motion::kCanonicalJointCount; ++c) {
      Eigen::Vector3d& p = out.positions[i * kJoints + static_cast<std::size_t>(c)];
      p = w < 1e-9 || a == b ? track.at(a, c) : Eigen::Vector3d((1 - w) * track.at(a, c) + w * track.at(b, c));
    }
  }
  return out;
}

CanonicalTrack track_at_rate(const CanonicalTrack& track, double fps) {
  if (track.frames < 1) throw Error("feedback: the dance has no frame");
  const double step = motion::resample_step(track.fps, fps);
  const int frames = static_cast<int>(std::floor((track.frames - 1) / step + 1e-9)) + 1;
  std::vector<double> source(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) source[static_cast<std::size_t>(i)] = i * step;
  CanonicalTrack out = track_at_frames(track, source);
  out.fps = fps;
  return out;
}

std::vector<int> kinematic_beats(const CanonicalTrack& track) {
  std::vector<int> joints(kJoints);
  std::iota(joints.begin(), joints.end(), 0);
  return eval::motion_beats(track.positions, motion::kCanonicalJointCount, joints);
}

}  // namespace dancepro::pipeline
