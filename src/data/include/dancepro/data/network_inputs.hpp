// The networks' inputs of one dance, made one way for training, validation and `enhance`.
//
// A dance enters the networks in the canonical representation of DESIGN §4.3 as the training
// cache holds it: bone directions, the root track and the bone lengths rounded to float32. The
// MotionEnc input is then made from those rounded arrays (the directions chained with the bone
// lengths, get_glb, plus the root track), so that a dance given to `enhance` and the same dance
// read for training or validation give the networks bit-identical numbers.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "dancepro/data/dance_set.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::data {

struct DanceArrays {
  int frames = 0;
  std::vector<float> directions;              // frames × 60 (dance_set.hpp layout)
  std::vector<float> root_positions;          // frames × 3: the hips' world position
  std::array<float, kBoneCount> bone_lengths{};  // ℓ_b of the motion's skeleton
};

// Bone directions (FK with normalised quaternions), root track and bone lengths of `motion`'s
// canonical joints, rounded to float32.
DanceArrays dance_arrays(const motion::Motion& motion, const motion::CanonicalJoints& canonical);

// The MotionEnc input (motion::motion_features) of frames × 60 directions chained with `lengths`
// from the root track (frames × 3): frames × 126, frame-major.
std::vector<float> motion_features(std::span<const float> directions, std::span<const float> root_positions,
                                   const std::array<float, kBoneCount>& lengths);

}  // namespace dancepro::data
