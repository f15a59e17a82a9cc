// Forward kinematics of one frame and of whole motions, normalised or as the authors store them.
#include "dancepro/motion/forward_kinematics.hpp"

#include <array>
#include <cassert>

#include "dancepro/motion/rotations.hpp"

namespace dancepro::motion {
namespace {

// One frame's global transforms when the caller does not want them: on the stack for
// skeletons of up to 64 joints, so that FK of a frame allocates nothing.
template <typename T>
class FrameStorage {
 public:
  explicit FrameStorage(int joints) {
    if (joints > static_cast<int>(stack_.size())) heap_.resize(static_cast<std::size_t>(joints));
  }
  T* data() { return heap_.empty() ? stack_.data() : heap_.data(); }

 private:
  std::array<T, 64> stack_;
  std::vector<T> heap_;
};

// One frame's FK with the given bones (offsets of the skeleton, or of a motion's frame).
void normalised_frame(std::span<const int> parents, std::span<const Eigen::Vector3d> offsets,
                      std::span<const Eigen::Quaterniond> local, const Eigen::Vector3d& root_position,
                      std::span<Eigen::Vector3d> positions, std::span<Eigen::Quaterniond> global) {
  const int n = static_cast<int>(parents.size());
  assert(local.size() == parents.size() && positions.size() == local.size() && offsets.size() == local.size());
  assert(global.empty() || global.size() == local.size());
  FrameStorage<Eigen::Quaterniond> storage(global.empty() ? n : 0);
  Eigen::Quaterniond* g = global.empty() ? storage.data() : global.data();
  for (int j = 0; j < n; ++j) {
    const int parent = parents[j];
    const Eigen::Quaterniond r = local[j].normalized();
    if (parent < 0) {
      g[j] = r;
      positions[j] = root_position;
    } else {
      g[j] = g[parent] * r;
      positions[j] = positions[parent] + g[parent] * offsets[j];
    }
  }
}

void as_stored_frame(std::span<const int> parents, std::span<const Eigen::Vector3d> offsets,
                     std::span<const Eigen::Quaterniond> local, const Eigen::Vector3d& root_position,
                     std::span<Eigen::Vector3d> positions) {
  const int n = static_cast<int>(parents.size());
  assert(local.size() == parents.size() && positions.size() == local.size() && offsets.size() == local.size());
  FrameStorage<Eigen::Matrix3d> storage(n);
  Eigen::Matrix3d* g = storage.data();
  for (int j = 0; j < n; ++j) {
    const int parent = parents[j];
    const Eigen::Matrix3d r = matrix_as_stored(local[j]);
    if (parent < 0) {
      g[j] = r;
      positions[j] = root_position;
    } else {
      g[j].noalias() = g[parent] * r;
      positions[j] = positions[parent] + g[parent] * offsets[j];
    }
  }
}

// All frames of `motion` into frames × joints positions; `root` gives p_0 of frame t.
template <typename Root>
std::vector<Eigen::Vector3d> positions_of(const Motion& motion, QuaternionMatrix conversion,
                                          Root root) {
  const auto joints = static_cast<std::size_t>(motion.joint_count());
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(motion.frames) * joints);
  for (int t = 0; t < motion.frames; ++t) {
    const std::span<Eigen::Vector3d> out(positions.data() + t * joints, joints);
    if (conversion == QuaternionMatrix::Normalised) {
      normalised_frame(motion.skeleton.parents, motion.offsets(t), motion.frame(t), root(t), out, {});
    } else {
      as_stored_frame(motion.skeleton.parents, motion.offsets(t), motion.frame(t), root(t), out);
    }
  }
  return positions;
}

}  // namespace

void forward_kinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> local,
                        const Eigen::Vector3d& root_position, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global) {
  normalised_frame(skeleton.parents, skeleton.offsets, local, root_position, positions, global);
}

void forward_kinematics(const Motion& motion, int t, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global) {
  normalised_frame(motion.skeleton.parents, motion.offsets(t), motion.frame(t), motion.root_positions[t], positions,
                   global);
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
    positions[j] = parent < 0 ? Eigen::Vector3d::Zero()
                              : Eigen::Vector3d(positions[parent] + skeleton.offsets[j]);
  }
  return positions;
}

}  // namespace dancepro::motion
