// The networks' inputs of a dance (data/network_inputs.hpp) on files whose root is not the hips.
#include "dancepro/data/network_inputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dancepro/motion/canonical_rig.hpp"
#include "support/dancer_files.hpp"

namespace dancepro::data {
namespace {

TEST(NetworkInputs, TheRootTrackIsTheHipsWhereverTheFileRootIs) {
  const motion::BvhFile aistpp = motion::read_bvh(test::val_dance(0).bvh);
  const motion::Motion original = motion::motion_from_bvh(aistpp);
  const DanceArrays there = dance_arrays(original, motion::kAistppCanonicalJoints);
  // Where the hips are the root (AIST++), the track is the file's own, rounded to float32.
  ASSERT_EQ(there.root_positions.size(), 3 * static_cast<std::size_t>(original.frames));
  for (int t = 0; t < original.frames; ++t)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(there.root_positions[3 * t + k], static_cast<float>(original.root_positions[t][k]));
  // Below a static reference root, with the track in the hips' own channels, it is the same
  // track: the float64 positions agree to ~1e-12, so their float32 roundings to one ulp.
  const motion::BvhFile file = test::humanoid_suffixed(aistpp);
  motion::CanonicalRig rig = motion::make_rig(motion::skeleton_from_bvh(file), {}, "dance.bvh");
  const motion::Motion file_motion = motion::motion_from_bvh(file);
  motion::frame_rig(rig, file_motion, {}, "dance.bvh");
  const DanceArrays here = dance_arrays(motion::to_rig_motion(rig, file_motion), rig.canonical);
  ASSERT_EQ(here.root_positions.size(), there.root_positions.size());
  for (std::size_t i = 0; i < here.root_positions.size(); ++i) {
    const float ulp = std::numeric_limits<float>::epsilon() * std::max(1.0f, std::abs(there.root_positions[i]));
    ASSERT_LE(std::abs(here.root_positions[i] - there.root_positions[i]), ulp) << i;
  }
}

}  // namespace
}  // namespace dancepro::data
