// One amateur copy of one professional dance: the whole of DESIGN §5.3 in one call, for the
// `augment` tool and for a data loader that makes amateurs on the spot.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/key_frames.hpp"
#include "dancepro/augment/random_stream.hpp"
#include "dancepro/augment/spatial_disturbance.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::augment {

// What every copy of a dance shares (no randomness): FK, motion beats, key points, bone classes.
struct DanceAnalysis {
  std::vector<Eigen::Vector3d> positions;  // frames × joints global FK positions (file units)
  std::vector<int> beats;                  // motion_beats
  KeyFrames keys;                          // key_frames
  std::vector<BoneClass> classes;          // bone_classes (all Fixed when spatial is off)
};

// Throws dancepro::Error for a dance that cannot be augmented: too short for the key points, a
// skeleton without the joints to blend, or an invalid config.
DanceAnalysis analyse_dance(const motion::Motion& professional, const AugmentConfig& config);

struct AmateurDance {
  // The amateur on the professional's skeleton and frame count. Under Quirks::Authors its
  // rotations are raw lerped quaternions and not unit (normalise before treating them as
  // rotations, as the BVH writer does); under Quirks::Dancepro they are unit.
  motion::Motion motion;
  // [T] music (= professional) frame j → fractional amateur frame (ground_truth.hpp).
  std::vector<double> gt_index;
  // [T] amateur frame t → fractional professional frame shown there (the authors' `target`).
  std::vector<double> sources;
  std::vector<int> beats;
  KeyFrames keys;
  std::vector<double> key_weights;  // keys × joints, key-major; all 1 when spatial is off
  std::vector<double> shifts;       // per key point: k'_n − k_n in frames (0 at both ends)
  int shift_draws = 0;              // attempts draw_shifts needed
  int hemisphere_flips = 0;         // amateur frames blended across opposite-sign quaternions
  bool gt_last_floored = false;     // Quirks::Authors: matrix()'s floor changed the last gt value
};

// The steps, in the authors' order and with their order of draws: key weights (joints × keys),
// per-frame weights, blend, IK from the professional rotations (root position fixed), then shifts
// (K − 2 per attempt), warp, and the ground truth. `ik_threads` is passed to motion::jacobian_ik
// (1 when dances run in parallel). The result depends only on the inputs and `stream`'s state.
AmateurDance augment_dance(const motion::Motion& professional, const DanceAnalysis& analysis,
                           const AugmentConfig& config, UniformStream& stream, int ik_threads = 1);

// analyse_dance, then the above.
AmateurDance augment_dance(const motion::Motion& professional, const AugmentConfig& config,
                           UniformStream& stream, int ik_threads = 1);

}  // namespace dancepro::augment
