// Back to rotations analytically: swings, least-squares fits, residual swings, top-down.
#include "dancepro/motion/rotations_from_directions.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"

namespace dancepro::motion {
namespace {

// A canonical bone as a chain of skeleton joints: `path` runs from the first joint below the
// joint that aims it to the bone's end (the canonical joint `role`).
struct BoneChain {
  int role = 0;
  std::vector<int> path;
};

// What the solver needs to know about the skeleton, built once per call.
struct Plan {
  // Per skeleton joint: the bones it aims. A canonical joint aims the bones to its canonical
  // children. Where it aims several (a best fit, exact only for a rigid configuration), the
  // skipped joint nearest each bone's end that has a single child aims that bone once more, so
  // that it lands exactly: AIST++'s LHipJoint/RHipJoint/LowerBack below the hips and
  // Neck/LeftShoulder/RightShoulder below Spine1, SMPL's collars.
  std::vector<std::vector<BoneChain>> aims;
  int hips = 0;  // skeleton index of the canonical hips
};

// The canonical parent whose joint aims bone c: the nearest canonical ancestor that is not a
// pass-through joint.
int aiming_role(int c, const CanonicalJoints& canonical, std::span<const int> pass_through) {
  int p = kCanonicalParents[c];
  while (p > 0 && std::find(pass_through.begin(), pass_through.end(), canonical[p]) != pass_through.end())
    p = kCanonicalParents[p];
  return p;
}

Plan make_plan(const Skeleton& skeleton, const CanonicalJoints& canonical, std::span<const int> pass_through) {
  const int n = skeleton.joint_count();
  Plan plan;
  plan.aims.resize(static_cast<std::size_t>(n));
  plan.hips = canonical[0];
  std::vector<int> children(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    if (skeleton.parents[j] >= 0) ++children[skeleton.parents[j]];
  }
  const auto passes = [&](int c) {
    return std::find(pass_through.begin(), pass_through.end(), canonical[c]) != pass_through.end();
  };
  std::vector<int> canonical_children(kCanonicalJointCount, 0);
  for (int c = 1; c < kCanonicalJointCount; ++c)
    if (!passes(c)) ++canonical_children[aiming_role(c, canonical, pass_through)];
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    if (passes(c)) continue;  // its bone is aimed together with its child's
    const int aimer = aiming_role(c, canonical, pass_through);
    const int start = canonical[aimer];
    BoneChain chain{c, {}};
    for (int j = canonical[c]; j != start; j = skeleton.parents[j]) {
      if (j < 0) {
        throw Error("rotations_from_positions: canonical joint '" +
                    std::string(kCanonicalRoles[c]) + "' does not descend from '" +
                    std::string(kCanonicalRoles[aimer]) + "'");
      }
      chain.path.insert(chain.path.begin(), j);
    }
    if (canonical_children[aimer] > 1) {
      for (std::size_t i = chain.path.size() - 1; i-- > 0;) {
        const bool passing = std::find(pass_through.begin(), pass_through.end(), chain.path[i]) != pass_through.end();
        if (children[chain.path[i]] != 1 || passing) continue;
        const auto rest = chain.path.begin() + static_cast<std::ptrdiff_t>(i) + 1;
        plan.aims[chain.path[i]].push_back(BoneChain{c, std::vector<int>(rest, chain.path.end())});
        break;
      }
    }
    plan.aims[start].push_back(std::move(chain));
  }
  return plan;
}

// The rotation S minimising Σ |S u_i − v_i|² (Kabsch): with H = Σ u_i v_iᵀ = U Σ Vᵀ,
// S = V diag(1, 1, det(V Uᵀ)) Uᵀ.
Eigen::Quaterniond best_fit_rotation(std::span<const Eigen::Vector3d> u,
                                     std::span<const Eigen::Vector3d> v) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < u.size(); ++i) h += u[i] * v[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  return Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixV() * d * svd.matrixU().transpose()));
}

// The per-frame arrays of the solve, allocated once per call.
struct Scratch {
  explicit Scratch(int joints)
      : global(static_cast<std::size_t>(joints)), position(static_cast<std::size_t>(joints)) {}
  std::vector<Eigen::Quaterniond> global;
  std::vector<Eigen::Vector3d> position;               // FK with the root at the origin
  std::vector<Eigen::Vector3d> from_joint, to_target;  // the aims of one joint
};

// One frame: `reference` and `out` are joint_count() local rotations, `offsets` the frame's bones
// (Motion::offsets), `targets` the 21 canonical target positions relative to the hips.
void solve_frame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> offsets, const Plan& plan,
                 std::span<const Eigen::Quaterniond> reference,
                 std::span<const Eigen::Vector3d> targets, std::span<Eigen::Quaterniond> out,
                 Scratch& scratch) {
  auto& [global, position, from_joint, to_target] = scratch;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j];
    const Eigen::Quaterniond parent_global =
        parent < 0 ? Eigen::Quaterniond::Identity() : global[parent];
    position[j] = parent < 0
                      ? Eigen::Vector3d::Zero()
                      : Eigen::Vector3d(position[parent] + parent_global * offsets[j]);
    Eigen::Quaterniond g = parent_global * reference[j].normalized();
    if (!plan.aims[j].empty()) {
      // Targets are relative to the hips, wherever this frame's FK put them.
      const Eigen::Vector3d& hips = position[plan.hips];
      from_joint.clear();
      to_target.clear();
      for (const BoneChain& chain : plan.aims[j]) {
        Eigen::Vector3d reach = Eigen::Vector3d::Zero();
        Eigen::Quaterniond along = g;
        for (std::size_t i = 0; i < chain.path.size(); ++i) {
          reach += along * offsets[chain.path[i]];
          if (i + 1 < chain.path.size()) along = along * reference[chain.path[i]].normalized();
        }
        const Eigen::Vector3d wanted = hips + targets[chain.role] - position[j];
        if (reach.squaredNorm() > 0 && wanted.squaredNorm() > 0) {
          from_joint.push_back(reach);
          to_target.push_back(wanted);
        }
      }
      if (from_joint.size() == 1) {
        g = Eigen::Quaterniond::FromTwoVectors(from_joint[0], to_target[0]) * g;
      } else if (from_joint.size() > 1) {
        g = best_fit_rotation(from_joint, to_target) * g;
      }
      g.normalize();
    }
    global[j] = g;
    Eigen::Quaterniond local = parent_global.conjugate() * g;
    if (local.dot(reference[j]) < 0) local.coeffs() = -local.coeffs();
    out[j] = local;
  }
}

}  // namespace

Motion rotations_from_positions(const Motion& reference, const CanonicalJoints& canonical,
                                std::span<const Eigen::Vector3d> canonical_positions,
                                std::span<const int> pass_through) {
  if (canonical_positions.size() !=
      static_cast<std::size_t>(reference.frames) * kCanonicalJointCount) {
    throw Error("rotations_from_positions: " + std::to_string(canonical_positions.size()) +
                " positions for " + std::to_string(reference.frames) + " frames of 21 joints");
  }
  const Plan plan = make_plan(reference.skeleton, canonical, pass_through);
  Motion out = reference;
  Scratch scratch(reference.joint_count());
  std::array<Eigen::Vector3d, kCanonicalJointCount> targets;
  for (int t = 0; t < reference.frames; ++t) {
    const Eigen::Vector3d* p =
        canonical_positions.data() + static_cast<std::size_t>(t) * kCanonicalJointCount;
    for (int c = 0; c < kCanonicalJointCount; ++c) targets[c] = p[c] - p[0];
    solve_frame(reference.skeleton, reference.offsets(t), plan, reference.frame(t), targets, out.frame(t), scratch);
  }
  return out;
}

Motion rotations_from_directions(const Motion& reference, const CanonicalJoints& canonical,
                                 std::span<const Eigen::Vector3d> directions,
                                 std::span<const int> pass_through) {
  if (directions.size() != static_cast<std::size_t>(reference.frames) * kCanonicalBoneCount) {
    throw Error("rotations_from_directions: " + std::to_string(directions.size()) +
                " directions for " + std::to_string(reference.frames) + " frames of 20 bones");
  }
  // Chain the directions into positions with the reference's bone lengths of the same frame:
  // where a bone spans skipped joints that have length (Mixamo's Spine1), its chord depends on
  // their rotations, which the result keeps from the reference; elsewhere this is ℓ.
  const std::vector<Eigen::Vector3d> chords =
      select_canonical(root_relative_positions(reference), reference.joint_count(), canonical);
  std::vector<Eigen::Vector3d> targets(chords.size());
  for (std::size_t t = 0; t < static_cast<std::size_t>(reference.frames); ++t) {
    const Eigen::Vector3d* chord = chords.data() + t * kCanonicalJointCount;
    const Eigen::Vector3d* d = directions.data() + t * kCanonicalBoneCount;
    Eigen::Vector3d* p = targets.data() + t * kCanonicalJointCount;
    p[0].setZero();
    for (int c = 1; c < kCanonicalJointCount; ++c) {
      const int parent = kCanonicalParents[c];
      const double norm = d[c - 1].norm();
      const double length = (chord[c] - chord[parent]).norm();
      p[c] = p[parent];
      if (norm > 0) p[c] += d[c - 1] * (length / norm);
    }
  }
  return rotations_from_positions(reference, canonical, targets, pass_through);
}

}  // namespace dancepro::motion
