// The 21 canonical joints' global positions of a dance, frame by frame: what the dancer's
// feedback measures (feedback.hpp), on the input and on the output alike.
//
// A track holds positions only, in the file's world and units (or the rig's y-up world: the
// feedback's quantities do not depend on a fixed rotation of the world, and come as ratios or in
// units of time). It can be resampled to the networks' 60 fps and read at fractional frames, both
// by linear interpolation of the positions.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::pipeline {

struct CanonicalTrack {
  double fps = 60;
  int frames = 0;
  std::vector<Eigen::Vector3d> positions;  // frames × 21, row-major, canonical order

  const Eigen::Vector3d& at(int t, int c) const {
    return positions[static_cast<std::size_t>(t) * motion::kCanonicalJointCount + static_cast<std::size_t>(c)];
  }
};

// FK of `motion` (its own skeleton and offsets; root translation included), the joints
// `canonical` names.
CanonicalTrack canonical_track(const motion::Motion& motion, const motion::CanonicalJoints& canonical);

// The canonical rows of FK positions already computed (frames × joint_count, e.g.
// eval::DancePositions::global). Throws dancepro::Error for a size that is not whole frames.
CanonicalTrack canonical_track(std::span<const Eigen::Vector3d> positions, int joint_count,
                               const motion::CanonicalJoints& canonical, double fps);

// Frame i of the result is frame `frames[i]` of `track` (fractional, clamped to its ends): the
// two neighbours blended linearly, a whole frame copied. The rate stays the track's. Throws
// dancepro::Error for an empty track or a non-finite frame.
CanonicalTrack track_at_frames(const CanonicalTrack& track, std::span<const double> frames);

// The track at `fps`, spanning the same time, with motion::resample's frame count and snapping
// of even rates (120 → 60 keeps every second frame exactly).
CanonicalTrack track_at_rate(const CanonicalTrack& track, double fps);

// The track's kinematic beats (eval::motion_beats, Bailando's: strict minima of the smoothed mean
// speed of the 21 joints), as enhance finds them on its input and output.
std::vector<int> kinematic_beats(const CanonicalTrack& track);

}  // namespace dancepro::pipeline
