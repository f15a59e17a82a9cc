#include "dancepro/motion/rotations_from_directions.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

// The reference with every rotation replaced by identity: nothing of the answer is in it except
// the twists (which are then identity as well) and the joints outside the 21.
Motion flattened(Motion motion) {
  std::fill(motion.rotations.begin(), motion.rotations.end(), Eigen::Quaterniond::Identity());
  return motion;
}

double shortest_bone(const Motion& motion) {
  const BoneLengths lengths = canonical_bone_lengths(motion.skeleton, kAistppCanonicalJoints);
  return *std::min_element(lengths.begin() + 1, lengths.end());
}

TEST(RotationsFromDirections, ReproducesEverySharedDanceFromAnyReference) {
  // The acceptance: FK of the rebuilt rotations reproduces the joint positions within
  // 1e-3 bone lengths; being analytic, it does so to rounding, even from an identity reference.
  for (const auto& path : test::shared_dance_paths()) {
    SCOPED_TRACE(path.filename().string());
    const Motion motion = test::load_motion(path);
    const auto directions = bone_directions(motion, kAistppCanonicalJoints);
    const Motion rebuilt =
        rotations_from_directions(flattened(motion), kAistppCanonicalJoints, directions);
    // Tolerance: rebuilt_position_tolerance (kinematics_fixtures.hpp), far inside the issue's
    // 1e-3 bone lengths.
    EXPECT_LT(test::max_distance(global_positions(rebuilt), global_positions(motion)), test::rebuilt_position_tolerance());
  }
}

TEST(RotationsFromDirections, BvhRoundTripOfEverySharedDance) {
  // BVH → directions → rotations → BVH (6 decimals) → read → FK: the original positions.
  for (const auto& path : test::shared_dance_paths()) {
    SCOPED_TRACE(path.filename().string());
    const BvhFile original = read_bvh(path);
    const Motion motion = motion_from_bvh(original);
    const Motion rebuilt = rotations_from_directions(
        motion, kAistppCanonicalJoints, bone_directions(motion, kAistppCanonicalJoints));
    const Motion read_back =
        motion_from_bvh(parse_bvh(format_bvh(bvh_from_motion(rebuilt, original)), path.string()));
    // The acceptance (a requirement): 1e-3 of the shortest bone. The 6 printed decimals
    // move each Euler angle by ≤ 0.5e-6°, ≤ 2.6e-8 rad a joint, 1e-5 units over 9 joints of the
    // 44-unit reach, 75 times inside it.
    EXPECT_LT(test::max_distance(global_positions(read_back), global_positions(motion)),
              1e-3 * shortest_bone(motion));
  }
}

TEST(RotationsFromDirections, KeepsTheReferenceTwistOfASingleChildJoint) {
  // Twisting the left elbow (LeftForeArm) about its bone and untwisting the wrist by as much
  // moves no joint, so the directions do not see it: the result takes the reference's twist,
  // whichever it is.
  const Motion source = test::first_frames(test::load_motion(test::first_shared_dance()), 60);
  Motion twisted = source;
  const Eigen::AngleAxisd twist(0.7,
                                source.skeleton.offsets[20].normalized());  // LeftHand's offset
  for (int t = 0; t < twisted.frames; ++t) {
    twisted.rotation(t, 19) = twisted.rotation(t, 19) * twist;
    twisted.rotation(t, 20) = twist.inverse() * twisted.rotation(t, 20);
  }
  // Tolerance: the twist and untwist add two quaternion products at one joint: one FK's bound.
  ASSERT_LT(test::max_distance(global_positions(twisted), global_positions(source)), test::position_tolerance());
  const auto directions = bone_directions(source, kAistppCanonicalJoints);
  for (const Motion* reference : {&source, static_cast<const Motion*>(&twisted)}) {
    const Motion rebuilt =
        rotations_from_directions(*reference, kAistppCanonicalJoints, directions);
    for (int t = 0; t < rebuilt.frames; ++t) {
      for (int j = 0; j < rebuilt.joint_count(); ++j) {
        EXPECT_LT(test::rotation_angle(rebuilt.rotation(t, j), reference->rotation(t, j)), test::rebuilt_angle_tolerance())
            << "frame " << t << " joint " << j;
      }
    }
  }
}

TEST(RotationsFromDirections, JointsThatAimNothingKeepTheReference) {
  // The toes, the head and the hand tips: their rotations move no joint.
  const Motion source = test::first_frames(test::load_motion(test::first_shared_dance()), 30);
  std::mt19937 rng(5);
  const Motion reference = test::random_motion(source.skeleton, source.frames, 0.5, rng);
  const Motion rebuilt = rotations_from_directions(reference, kAistppCanonicalJoints,
                                                   bone_directions(source, kAistppCanonicalJoints));
  for (const int j : {5, 10, 16, 21, 26}) {
    for (int t = 0; t < rebuilt.frames; ++t) {
      // Exact in fact: these rotations are the reference's, normalised at most.
      EXPECT_LT(test::rotation_angle(rebuilt.rotation(t, j), reference.rotation(t, j)), test::angle_tolerance(1));
    }
  }
  EXPECT_LT(test::max_distance(root_relative_positions(rebuilt), root_relative_positions(source)),
            test::rebuilt_position_tolerance());
  EXPECT_EQ(rebuilt.root_positions, reference.root_positions);
}

TEST(RotationsFromDirections, SkippedJointsTakeOnlyWhatTheFitMisses) {
  // The zero-length joints below the hips and Spine1 correct the best fit of those two joints.
  // When the reference's are the source's the fit is exact, and they keep the reference's
  // rotations, however different the rest of the reference is.
  const Motion source = test::first_frames(test::load_motion(test::first_shared_dance()), 30);
  std::mt19937 rng(6);
  Motion reference = test::random_motion(source.skeleton, source.frames, 1.0, rng);
  const int skipped[] = {1, 6, 11, 14, 17, 22};
  for (int t = 0; t < source.frames; ++t) {
    for (const int j : skipped) reference.rotation(t, j) = source.rotation(t, j);
  }
  const Motion rebuilt = rotations_from_directions(reference, kAistppCanonicalJoints,
                                                   bone_directions(source, kAistppCanonicalJoints));
  for (int t = 0; t < rebuilt.frames; ++t) {
    for (const int j : skipped) {
      EXPECT_LT(test::rotation_angle(rebuilt.rotation(t, j), reference.rotation(t, j)), test::rebuilt_angle_tolerance());
    }
    EXPECT_LT(test::rotation_angle(rebuilt.rotation(t, 0), source.rotation(t, 0)), test::rebuilt_angle_tolerance());
  }
}

TEST(RotationsFromDirections, WorksWhereSkippedJointsHaveLength) {
  // Mixamo-like: the canonical spine → spine1 bone spans Spine1 and the clavicle bones span the
  // shoulders, joints with length that keep the reference's rotations. Where those are the
  // source's, the canonical joints come back exactly, whatever the rest of the reference is.
  std::vector<std::string> names = {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head"};
  std::vector<int> parents = {-1, 0, 1, 2, 3, 4};
  std::vector<Eigen::Vector3d> offsets = {{0, 0, 0},      {0, 1, 0.1}, {0, 1.1, 0},
                                          {0, 1.2, -0.1}, {0, 1.5, 0}, {0, 1, 0.2}};
  for (const std::string side : {"Left", "Right"}) {
    const double x = side == "Left" ? 1 : -1;
    const int spine2 = 3;
    const auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset) {
      names.push_back(side + name);
      parents.push_back(parent);
      offsets.push_back(offset);
      return static_cast<int>(names.size()) - 1;
    };
    const int shoulder = add("Shoulder", spine2, {x * 0.5, 1, 0});
    const int arm = add("Arm", shoulder, {x * 1.2, 0, 0});
    const int fore_arm = add("ForeArm", arm, {x * 2.5, 0, 0});
    const int hand = add("Hand", fore_arm, {x * 2.4, 0, 0});
    add("HandIndex1", hand, {x * 0.8, 0, 0});
    const int up_leg = add("UpLeg", 0, {x * 0.9, -0.5, 0});
    const int leg = add("Leg", up_leg, {0, -4, 0});
    const int foot = add("Foot", leg, {0, -4, 0.2});
    add("ToeBase", foot, {0, -0.5, 1.5});
  }
  const Skeleton skeleton = test::make_skeleton(names, parents, offsets);
  const CanonicalJoints canonical = resolve_canonical_joints(load_joint_map("mixamo"), skeleton);
  std::mt19937 rng(11);
  const Motion source = test::random_motion(skeleton, 20, 0.8, rng);
  Motion reference = test::random_motion(skeleton, 20, 0.8, rng);
  for (int t = 0; t < reference.frames; ++t) {
    for (const char* skipped : {"Spine1", "LeftShoulder", "RightShoulder"}) {
      const int j = skeleton.find(skipped);
      reference.rotation(t, j) = source.rotation(t, j);
    }
  }
  const Motion rebuilt =
      rotations_from_directions(reference, canonical, bone_directions(source, canonical));
  const auto want =
      select_canonical(root_relative_positions(source), skeleton.joint_count(), canonical);
  const auto got =
      select_canonical(root_relative_positions(rebuilt), skeleton.joint_count(), canonical);
  EXPECT_LT(test::max_distance(got, want), test::rebuilt_position_tolerance());
}

TEST(RotationsFromDirections, RejectsAFrameCountMismatch) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 10);
  const std::vector<Eigen::Vector3d> directions(9 * kCanonicalBoneCount, Eigen::Vector3d::UnitY());
  EXPECT_THROW(rotations_from_directions(motion, kAistppCanonicalJoints, directions), Error);
  EXPECT_THROW(rotations_from_positions(motion, kAistppCanonicalJoints, directions), Error);
}

}  // namespace
}  // namespace dancepro::motion
