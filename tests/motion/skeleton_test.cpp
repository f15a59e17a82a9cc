#include "dancepro/motion/skeleton.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

TEST(Skeleton, FromBvhKeepsTheAistppHierarchy) {
  const Skeleton skeleton = skeleton_from_bvh(read_bvh(test::first_shared_dance()));
  // DESIGN §4.1.
  const std::vector<std::string> names = {
      "Hips",         "LHipJoint",      "LeftUpLeg",     "LeftLeg",  "LeftFoot",
      "LeftToeBase",  "RHipJoint",      "RightUpLeg",    "RightLeg", "RightFoot",
      "RightToeBase", "LowerBack",      "Spine",         "Spine1",   "Neck",
      "Neck1",        "Head",           "LeftShoulder",  "LeftArm",  "LeftForeArm",
      "LeftHand",     "LeftHandIndex1", "RightShoulder", "RightArm", "RightForeArm",
      "RightHand",    "RightHandIndex1"};
  const std::vector<int> parents = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,  0,  11, 12,
                                    13, 14, 15, 13, 17, 18, 19, 20, 13, 22, 23, 24, 25};
  EXPECT_EQ(skeleton.names, names);
  EXPECT_EQ(skeleton.parents, parents);
  EXPECT_EQ(skeleton.offsets[2], Eigen::Vector3d(1.8, -1.4, 0.085));
  EXPECT_EQ(skeleton.offsets[19], Eigen::Vector3d(5.45, 0, 0));
}

TEST(Skeleton, FindReturnsTheIndexOrMinusOne) {
  const Skeleton skeleton = skeleton_from_bvh(read_bvh(test::first_shared_dance()));
  EXPECT_EQ(skeleton.find("Hips"), 0);
  EXPECT_EQ(skeleton.find("RightHandIndex1"), 26);
  EXPECT_EQ(skeleton.find("Tail"), -1);
}

TEST(Skeleton, RejectsSeveralRoots) {
  const BvhFile bvh = parse_bvh(
      "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "ROOT B\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0\n");
  ASSERT_EQ(bvh.joints.size(), 2u);
  EXPECT_THROW(skeleton_from_bvh(bvh), Error);
}

}  // namespace
}  // namespace dancepro::motion
