// The parameters of key-pose augmentation (DESIGN §5.3), one plain struct whose defaults are the
// paper's and the authors' code's, and the schema that reads it from YAML (`configs/augment.yaml`)
// and `key=value` overrides. Every length is in frames of the input; the defaults assume 60 fps
// (the AIST++ rate), so a dance at another rate is best resampled first (motion/resample.hpp).
#pragma once

#include <string>
#include <vector>

#include "dancepro/io/config.hpp"
#include "dancepro/motion/jacobian_ik.hpp"

namespace dancepro::augment {

// Whose behaviour the defect-prone steps follow (DESIGN §9).
//  Dancepro: slerp with hemisphere alignment in the temporal warp; shifted key points checked for
//            crossings *before* sorting (a crossing draw is redrawn); the ground truth is the exact
//            inverse of the warp.
//  Authors:  component-wise lerp of raw quaternions; the check runs after sorting (it never
//            fires); scipy's interpolation formula, `anti_target` and the in-place floor of the
//            last ground-truth value, reproduced operation by operation.
enum class Quirks { Dancepro, Authors };

// Where the U(−3, 3) draws of one amateur copy come from (random_stream.hpp).
//  Dancepro: MT19937 seeded from splitmix64 of (seed, dance name, copy): independent of the order
//            and thread count, and of the other dances in the list.
//  Numpy:    the authors' numpy stream, `np.random.seed(seed + 1000·k + split_index)` — with
//            seed 0 the seed rule of ../shared/data/amateur_val (their val set, draw for draw).
enum class RngStream { Dancepro, Numpy };

// DESIGN §5.3 step 2: velocity-direction reversals.
struct BeatSettings {
  double threshold = -0.5;  // a frame is a beat candidate when min_j cos(turn) < threshold
  int min_gap = 60;         // frames: a beat must be more than this after the previous one
};

// DESIGN §5.3 step 3.
struct KeySettings {
  int spacing = 180;   // frames per key point (the authors' beat_pad, 3 s at 60 fps)
  int min_count = 4;   // at least this many key points, the first and last frame included
};

// DESIGN §5.3 steps 4–5.
struct SpatialSettings {
  bool enabled = true;  // false: the amateur keeps the professional's poses (no blend, no IK)
  double alpha = 1.1;   // weight = alpha·tanh(U(−3,3)) + beta, then the majority-vote sign trick
  double beta = 1.3;
  // Bones (named by their child joint) blended toward −up ("limb") or +up ("spine"); every
  // other bone keeps its global vector. A skeleton that lacks one of them cannot be augmented.
  std::vector<std::string> limb_joints = {
      "LeftLeg",     "LeftFoot",  "LeftToeBase",    "RightLeg",    "RightFoot", "RightToeBase",
      "LeftForeArm", "LeftHand",  "LeftHandIndex1", "RightForeArm", "RightHand", "RightHandIndex1"};
  std::vector<std::string> spine_joints = {"Spine", "Spine1", "Neck1", "Head"};
  std::vector<double> up = {0.0, 1.0, 0.0};  // the skeleton's up axis (BVH is y-up)
};

// DESIGN §5.3 step 7.
struct TemporalSettings {
  bool enabled = true;  // false: no shifts, the amateur is in the professional's time (g(j) = j)
  double alpha = 50.0;  // shift = alpha·tanh(U(−3,3)) + beta frames, per interior key point
  double beta = 0.0;
  int max_draws = 1000;  // a dance whose shifts are rejected this often is skipped
};

struct AugmentConfig {
  BeatSettings beats;
  KeySettings keys;
  SpatialSettings spatial;
  motion::JacobianIkSettings ik;  // DESIGN §5.3 step 6: 20 iterations, damping 4
  TemporalSettings temporal;
  std::string quirks = "dancepro";  // dancepro | authors (enum Quirks)
  std::string rng = "dancepro";     // dancepro | numpy (enum RngStream)
  int bvh_decimals = 6;             // digits of the written MOTION values (the authors: 4)
};

// The schema over `config`'s members (paths such as "spatial.alpha", "quirks").
io::ConfigSchema augment_config_schema(AugmentConfig& config);

// The config's string choices as enums; throw dancepro::Error for an unknown value.
Quirks quirks_of(const AugmentConfig& config);
RngStream rng_stream_of(const AugmentConfig& config);

// Throws dancepro::Error naming the first field that is out of range (negative counts, a zero
// up vector, fewer than 2 key points, ...), so that bad settings fail before any work is done.
void validate(const AugmentConfig& config);

}  // namespace dancepro::augment
