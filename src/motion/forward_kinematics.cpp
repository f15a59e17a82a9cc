#include "dancepro/motion/forward_kinematics.hpp"

#include <cassert>

#include "dancepro/motion/rotations.hpp"

namespace dancepro::motion {
namespace {

// All frames of `motion` into frames × joints positions; `root` gives p_0 of frame t.
template <typename Root>
std::vector<Eigen::Vector3d> positions_of(const Motion& motion, QuaternionMatrix conversion,
                                          Root root) {
  const auto joints = static_cast<std::size_t>(motion.joint_count());
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(motion.frames) * joints);
  for (int t = 0; t < motion.frames; ++t) {
    const std::span<Eigen::Vector3d> out(positions.data() + t * joints, joints);
    if (conversion == QuaternionMatrix::Normalised) {
      forward_kinematics(motion.skeleton, motion.frame(t), root(t), out);
    } else {
      forward_kinematics_as_stored(motion.skeleton, motion.frame(t), root(t), out);
    }
  }
  return positions;
}

}  // namespace

void forward_kinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> local,
                        const Eigen::Vector3d& root_position, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global) {
  const int n = skeleton.joint_count();
  assert(local.size() == static_cast<std::size_t>(n) && positions.size() == local.size());
  assert(global.empty() || global.size() == local.size());
  // Global rotations live on the stack for the usual sizes; the output span when given.
  constexpr int kStack = 64;
  Eigen::Quaterniond stack[kStack];
  std::vector<Eigen::Quaterniond> heap;
  Eigen::Quaterniond* g = global.empty() ? stack : global.data();
  if (global.empty() && n > kStack) {
    heap.resize(static_cast<std::size_t>(n));
    g = heap.data();
  }
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.parents[j];
    const Eigen::Quaterniond r = local[j].normalized();
    if (parent < 0) {
      g[j] = r;
      positions[j] = root_position;
    } else {
      g[j] = g[parent] * r;
      positions[j] = positions[parent] + g[parent] * skeleton.offsets[j];
    }
  }
}

void forward_kinematics_as_stored(const Skeleton& skeleton,
                                  std::span<const Eigen::Quaterniond> local,
                                  const Eigen::Vector3d& root_position,
                                  std::span<Eigen::Vector3d> positions) {
  const int n = skeleton.joint_count();
  assert(local.size() == static_cast<std::size_t>(n) && positions.size() == local.size());
  constexpr int kStack = 64;
  Eigen::Matrix3d stack[kStack];
  std::vector<Eigen::Matrix3d> heap;
  Eigen::Matrix3d* g = stack;
  if (n > kStack) {
    heap.resize(static_cast<std::size_t>(n));
    g = heap.data();
  }
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.parents[j];
    const Eigen::Matrix3d r = matrix_as_stored(local[j]);
    if (parent < 0) {
      g[j] = r;
      positions[j] = root_position;
    } else {
      g[j].noalias() = g[parent] * r;
      positions[j] = positions[parent] + g[parent] * skeleton.offsets[j];
    }
  }
}

std::vector<Eigen::Vector3d> global_positions(const Motion& motion, QuaternionMatrix conversion) {
  return positions_of(motion, conversion, [&](int t) { return motion.root_positions[t]; });
}

std::vector<Eigen::Vector3d> root_relative_positions(const Motion& motion,
                                                     QuaternionMatrix conversion) {
  return positions_of(motion, conversion, [](int) { return Eigen::Vector3d::Zero().eval(); });
}

std::vector<Eigen::Vector3d> rest_positions(const Skeleton& skeleton) {
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(skeleton.joint_count()));
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j];
    positions[j] = parent < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(positions[parent] + skeleton.offsets[j]);
  }
  return positions;
}

}  // namespace dancepro::motion
