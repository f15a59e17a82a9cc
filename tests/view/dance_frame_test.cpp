#include "dancepro/view/dance_frame.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <numbers>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/view/limbs.hpp"
#include "support/test_paths.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

namespace fs = std::filesystem;

// The val dance stood on its back: its world turned +90° about x, so that its up is +z. Written
// with the shortest round-trip digits, so the file holds exactly the turned motion.
fs::path z_up_copy() {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  motion::Motion m = motion::motion_from_bvh(bvh);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  for (int t = 0; t < m.frames; ++t) {
    m.rotation(t, 0) = turn * m.rotation(t, 0);
    m.root_positions[t] = turn * m.root_positions[t];
  }
  const fs::path out = dancepro::test::output_dir("z-up") / "z_up.bvh";
  motion::write_bvh(out, motion::bvh_from_motion(m, bvh), {.decimals = motion::kShortestRoundTrip});
  return out;
}

TEST(DanceFrame, AnAistppDanceIsYUpWithItsLimbs) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  const DancePoints points = dance_points(bvh);
  const DanceFrame frame = frame_dance(bvh, points, "auto", "auto", "val.bvh");
  EXPECT_EQ(frame.up_axis, "y");
  EXPECT_TRUE(frame.up_detected);
  EXPECT_EQ(frame.to_y_up.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  ASSERT_EQ(frame.limbs.size(), 32u);
  EXPECT_EQ(frame.limbs[20], limb_index("left_arm"));   // LeftHand
  EXPECT_EQ(frame.limbs[31], limb_index("right_arm"));  // the RightHandIndex1 End Site
}

TEST(DanceFrame, TurnsAZUpDanceUpright) {
  const fs::path z_up = z_up_copy();
  const motion::BvhFile bvh = motion::read_bvh(z_up);
  DancePoints points = dance_points(bvh);
  const DanceFrame frame = frame_dance(bvh, points, "auto", "auto", z_up.string());
  EXPECT_EQ(frame.up_axis, "z");
  EXPECT_TRUE(frame.up_detected);
  turn_y_up(points, frame.to_y_up);
  const DancePoints upright = dance_points(motion::read_bvh(test::val_dance()));
  // The same dance again: Euler angles to quaternions and FK down chains of up to ten joints,
  // then one more rotation, are some thousand roundings of the largest coordinate.
  const double bound = 1000 * std::numeric_limits<double>::epsilon() * test::largest_coordinate(upright.positions);
  double worst = 0;
  for (std::size_t i = 0; i < points.positions.size(); ++i)
    worst = std::max(worst, (points.positions[i] - upright.positions[i]).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, bound);
}

TEST(DanceFrame, TakesTheUpAxisItIsGiven) {
  const fs::path z_up = z_up_copy();
  const motion::BvhFile bvh = motion::read_bvh(z_up);
  const DanceFrame frame = frame_dance(bvh, dance_points(bvh), "auto", "z", z_up.string());
  EXPECT_EQ(frame.up_axis, "z");
  EXPECT_FALSE(frame.up_detected);
  EXPECT_TRUE((frame.to_y_up * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY()));
}

TEST(DanceFrame, ShowsASkeletonNoMapFitsInOneColourAndAsItIsGiven) {
  const motion::BvhFile bvh = motion::parse_bvh(
      "HIERARCHY\nROOT Base\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " JOINT Elbow\n {\n  OFFSET 0 0 3\n  CHANNELS 1 Xrotation\n  End Site\n  {\n   OFFSET 0 0 2\n  }\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.04\n0 0 0 0\n10 0 0 20\n");
  const DancePoints points = dance_points(bvh);
  const DanceFrame as_is = frame_dance(bvh, points, "auto", "auto", "arm.bvh");
  EXPECT_TRUE(as_is.limbs.empty());
  EXPECT_EQ(as_is.up_axis, "y");
  const DanceFrame given = frame_dance(bvh, points, "auto", "-x", "arm.bvh");
  EXPECT_TRUE((given.to_y_up * -Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
}

TEST(DanceFrame, ANamedMapMustFit) {
  const motion::BvhFile bvh = motion::read_bvh(test::val_dance());
  try {
    frame_dance(bvh, dance_points(bvh), "smpl24", "auto", "val.bvh");
    FAIL() << "the SMPL map was taken for an AIST++ skeleton";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "val.bvh");
  }
}

}  // namespace
}  // namespace dancepro::view
