// Shared inputs of the kinematics tests: the shared AIST++ dances, small synthetic skeletons, and
// distances between position arrays.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/motion.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"

namespace dancepro::test {

// The 40 shared val/test dances (DESIGN §3.1), sorted.
inline std::vector<std::filesystem::path> shared_dance_paths() {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(shared_dir() / "data/aistpp/bvh")) {
    if (entry.path().extension() == ".bvh") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// The 1,020 dances of the train, val and test splits (DESIGN §3.1), by name.
inline std::vector<std::string> split_dance_names() {
  std::vector<std::string> names;
  for (const std::string split : {"train", "val", "test"}) {
    std::ifstream list(shared_dir() / "data/aistpp/splits" / (split + ".txt"));
    for (std::string name; std::getline(list, name);) {
      if (!name.empty()) names.push_back(name);
    }
  }
  return names;
}

inline std::filesystem::path first_shared_dance() {
  return shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh";
}

inline motion::Motion load_motion(const std::filesystem::path& path) {
  return motion::motion_from_bvh(motion::read_bvh(path));
}

// The first `frames` frames of `motion`.
inline motion::Motion first_frames(const motion::Motion& motion, int frames) {
  motion::Motion out = motion;
  out.frames = std::min(frames, motion.frames);
  out.rotations.resize(static_cast<std::size_t>(out.frames) * motion.joint_count());
  out.root_positions.resize(static_cast<std::size_t>(out.frames));
  if (!out.translations.empty()) out.translations.resize(out.rotations.size());
  return out;
}

// Float64 tolerances of the kinematics tests (support/float_tolerance.hpp). The kinematics are
// our own compiled float64 code (SSE2, no FMA contraction, no run-time dispatch), so they give
// the same bits on every x86-64 CPU, except where glibc's sin, cos, acos or atan2 pick an FMA
// variant on some CPUs (each within an ulp); the bounds below hold either way.
//
// A joint of an FK chain costs a quaternion product (16 products, 12 sums), the rotation of its
// offset (about 30 operations) and the sum with its parent: 60 roundings at the magnitude of the
// positions. The AIST++ skeleton is 9 joints deep; its positions stay within |root| + the chain's
// offsets ≤ 26 + 18 = 44 file units on the shared dances.
inline constexpr double kFkRoundingsPerJoint = 60;
inline constexpr int kAistppDepth = 9;
inline constexpr double kAistppReach = 44;

// |a − b| for two float64 evaluations of positions within `magnitude` that chain `depth` joints.
constexpr double position_tolerance(double magnitude = kAistppReach, int depth = kAistppDepth) {
  return reordering_bound(magnitude, {kFkRoundingsPerJoint * depth}, kFloat64Roundoff);
}

// The angle between two unit quaternions that each chain `steps` rotations (products,
// conversions or normalisations, each ≤ 60 roundings of a unit component): an error δ in the
// components turns by about 2δ radians.
constexpr double angle_tolerance(int steps = kAistppDepth) {
  return 2 * reordering_bound(1.0, {kFkRoundingsPerJoint * steps}, kFloat64Roundoff);
}

// Rotations rebuilt from bone directions (rotations_from_directions): a direction is a
// difference of FK positions over its bone (≥ 0.75 units), so it errs by position_tolerance()
// over that length; the rotation aimed at it turns by as much, plus one conversion's rounding,
// and along a chain of 9 joints the errors add. Angles within that; positions within it times
// the 44-unit reach, plus one FK's bound.
constexpr double rebuilt_angle_tolerance() {
  return kAistppDepth * (position_tolerance() / 0.75 + angle_tolerance(1));
}
constexpr double rebuilt_position_tolerance() {
  return rebuilt_angle_tolerance() * kAistppReach + position_tolerance();
}

inline double max_distance(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, (a[i] - b[i]).norm());
  }
  return worst;
}

// The angle between the rotations of two quaternions (radians; sign-blind).
inline double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.normalized().angularDistance(b.normalized());
}

inline Eigen::Quaterniond random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized();
}

// A skeleton from names and parents, offsets given per joint.
inline motion::Skeleton make_skeleton(std::vector<std::string> names, std::vector<int> parents,
                                      std::vector<Eigen::Vector3d> offsets) {
  motion::Skeleton skeleton;
  skeleton.names = std::move(names);
  skeleton.parents = std::move(parents);
  skeleton.offsets = std::move(offsets);
  return skeleton;
}

// `frames` frames of random rotations (each joint within `spread` radians of identity) and a
// random root track.
inline motion::Motion random_motion(const motion::Skeleton& skeleton, int frames, double spread,
                                    std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1, 1);
  motion::Motion motion;
  motion.skeleton = skeleton;
  motion.frames = frames;
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const Eigen::Vector3d axis = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
      motion.rotations.emplace_back(Eigen::AngleAxisd(spread * uniform(rng), axis.normalized()));
    }
    motion.root_positions.emplace_back(10 * uniform(rng), 18 + uniform(rng), 10 * uniform(rng));
  }
  return motion;
}

}  // namespace dancepro::test
