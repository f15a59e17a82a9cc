#include "dancepro/view/limbs.hpp"

#include <gtest/gtest.h>

#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/skeleton.hpp"
#include "dancepro/view/dance_points.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

std::string limb_of(const DancePoints& points, const std::vector<int>& limbs, const std::string& name) {
  for (int p = 0; p < points.point_count(); ++p)
    if (points.names[p] == name) return limbs[p] < 0 ? "none" : std::string(kLimbNames[limbs[p]]);
  return "absent";
}

TEST(Limbs, EachAistppPointFallsIntoItsLimb) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  const DancePoints points = dance_points(bvh);
  const motion::Skeleton skeleton = motion::skeleton_from_bvh(bvh);
  const std::vector<int> limbs =
      point_limbs(points, motion::resolve_canonical_joints(motion::load_joint_map("aistpp"), skeleton));
  EXPECT_EQ(limb_of(points, limbs, "LeftHand"), "left_arm");
  EXPECT_EQ(limb_of(points, limbs, "LeftArm"), "left_arm");
  EXPECT_EQ(limb_of(points, limbs, "RightForeArm"), "right_arm");
  EXPECT_EQ(limb_of(points, limbs, "LeftUpLeg"), "left_leg");
  EXPECT_EQ(limb_of(points, limbs, "RightToeBase End Site"), "right_leg");
  EXPECT_EQ(limb_of(points, limbs, "Head End Site"), "spine_head");
  EXPECT_EQ(limb_of(points, limbs, "Hips"), "spine_head");
  // The zero-length joints that play no role take the limb of the role above them.
  EXPECT_EQ(limb_of(points, limbs, "LeftShoulder"), "spine_head");
  EXPECT_EQ(limb_of(points, limbs, "RHipJoint"), "spine_head");
}

TEST(Limbs, AJointAboveTheHipsHasNoLimb) {
  DancePoints points;
  points.names = {"Reference", "Hips", "LeftUpLeg"};
  points.parents = {-1, 0, 1};
  points.is_tip = {false, false, false};
  motion::CanonicalJoints canonical;
  canonical.fill(-1);
  canonical[0] = 1;
  canonical[1] = 2;
  EXPECT_EQ(point_limbs(points, canonical), (std::vector<int>{-1, limb_index("spine_head"), limb_index("left_leg")}));
}

TEST(Limbs, NamesAndRolesAgree) {
  EXPECT_EQ(limb_index("right_leg"), 3);
  EXPECT_EQ(limb_index("tail"), -1);
  EXPECT_EQ(limb_of_role(motion::canonical_role_index("left_hand_index")), limb_index("left_arm"));
  EXPECT_EQ(limb_of_role(motion::canonical_role_index("right_foot")), limb_index("right_leg"));
  EXPECT_EQ(limb_of_role(motion::canonical_role_index("neck")), limb_index("spine_head"));
}

}  // namespace
}  // namespace dancepro::view
