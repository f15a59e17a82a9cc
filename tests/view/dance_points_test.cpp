#include "dancepro/view/dance_points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

TEST(DancePoints, JointsComeFirstInFileOrderThenOneTipPerEndSite) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  const DancePoints points = dance_points(bvh);
  // AIST++: 27 joints, End Sites on the toes, the head and the hand tips (DESIGN §4.1).
  ASSERT_EQ(points.point_count(), 32);
  EXPECT_EQ(points.joint_count(), 27);
  EXPECT_EQ(points.frames, 480);
  EXPECT_EQ(points.frame_time, bvh.frame_time);
  for (int j = 0; j < 27; ++j) {
    EXPECT_EQ(points.names[j], bvh.joints[j].name);
    EXPECT_EQ(points.parents[j], bvh.joints[j].parent);
    EXPECT_FALSE(points.is_tip[j]);
  }
  EXPECT_EQ(points.names[27], "LeftToeBase End Site");
  EXPECT_EQ(points.parents[27], 5);
  EXPECT_EQ(points.names[29], "Head End Site");
  EXPECT_EQ(points.parents[31], 26);  // RightHandIndex1
  for (int p = 27; p < 32; ++p) EXPECT_TRUE(points.is_tip[p]);
}

TEST(DancePoints, JointPositionsAreTheGlobalFk) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  const DancePoints points = dance_points(bvh);
  const std::vector<Eigen::Vector3d> fk = motion::global_positions(motion::motion_from_bvh(bvh));
  // The same FK (forward_kinematics.hpp) frame by frame: the same operations, the same bits.
  for (int t = 0; t < points.frames; ++t)
    for (int j = 0; j < 27; ++j)
      ASSERT_EQ(points.positions[static_cast<std::size_t>(t) * 32 + j], fk[static_cast<std::size_t>(t) * 27 + j])
          << "frame " << t << " joint " << j;
}

TEST(DancePoints, TipsSitAtTheEndSiteOffsetFromTheirJoint) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  const DancePoints points = dance_points(bvh);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int t = 0; t < points.frames; t += 37) {
    for (int p = 27; p < 32; ++p) {
      const int joint = points.parents[p];
      const Eigen::Vector3d& tip = points.positions[static_cast<std::size_t>(t) * 32 + p];
      const Eigen::Vector3d& base = points.positions[static_cast<std::size_t>(t) * 32 + joint];
      const double length = bvh.joints[joint].end_site->norm();
      // A rotation keeps the offset's length; the error is a few roundings of the coordinates.
      EXPECT_NEAR((tip - base).norm(), length, 16 * eps * (tip.norm() + base.norm()));
    }
  }
}

TEST(DancePoints, TipsOfTheRestPoseAreJointPlusOffset) {
  const motion::BvhFile bvh = motion::parse_bvh(
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      " JOINT Spine\n {\n  OFFSET 0 2 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  End Site\n  {\n   OFFSET 0 1.5 0\n  }\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.04\n1 2 3 0 0 0 0 0 0\n1 2 3 0 0 0 90 0 0\n");
  const DancePoints points = dance_points(bvh);
  ASSERT_EQ(points.point_count(), 3);
  EXPECT_EQ(points.names[2], "Spine End Site");
  EXPECT_TRUE(points.positions[2].isApprox(Eigen::Vector3d(1, 5.5, 3)));
  // Frame 1 turns the spine 90° about z: its tip swings from +y to −x.
  EXPECT_TRUE(points.positions[5].isApprox(Eigen::Vector3d(-0.5, 4, 3)));
}

TEST(DancePoints, RejectsAFileWithoutFrames) {
  const motion::BvhFile bvh = motion::parse_bvh(
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\n"
      "MOTION\nFrames: 0\nFrame Time: 0.04\n");
  try {
    dance_points(bvh, "empty.bvh");
    FAIL() << "a file without frames was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "empty.bvh");
  }
}

}  // namespace
}  // namespace dancepro::view
