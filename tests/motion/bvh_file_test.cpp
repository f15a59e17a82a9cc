#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dancepro/motion/bvh.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

using C = ChannelType;

// Root with 6 channels, a child with 3, a grandchild with none.
BvhFile three_joints() {
  BvhFile bvh;
  bvh.joints.push_back({"Hips", -1, Eigen::Vector3d::Zero(),
                        {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Yrotation, C::Xrotation},
                        std::nullopt});
  bvh.joints.push_back({"Spine", 0, Eigen::Vector3d(0, 1, 0), {C::Zrotation, C::Xrotation, C::Yrotation}, std::nullopt});
  bvh.joints.push_back({"Head", 1, Eigen::Vector3d(0, 1, 0), {}, Eigen::Vector3d(0, 0.5, 0)});
  bvh.frame_count = 2;
  bvh.frame_time = 0.025;
  for (int i = 0; i < 18; ++i) bvh.values.push_back(i);
  return bvh;
}

TEST(BvhFile, NamesEachChannelAndItsAxis) {
  EXPECT_EQ(channel_name(C::Xposition), "Xposition");
  EXPECT_EQ(channel_name(C::Zrotation), "Zrotation");
  EXPECT_EQ(axis_of(C::Yposition), 1);
  EXPECT_EQ(axis_of(C::Zrotation), 2);
  EXPECT_TRUE(is_rotation(C::Xrotation));
  EXPECT_FALSE(is_rotation(C::Zposition));
}

TEST(BvhFile, FindsChannelsByNameInAnyCase) {
  EXPECT_EQ(channel_from_name("Yrotation"), C::Yrotation);
  EXPECT_EQ(channel_from_name("XPOSITION"), C::Xposition);
  EXPECT_EQ(channel_from_name("Wrotation"), std::nullopt);
  EXPECT_EQ(channel_from_name(""), std::nullopt);
}

TEST(BvhFile, LaysOutChannelsJointByJoint) {
  const BvhFile bvh = three_joints();
  EXPECT_EQ(bvh.channel_count(), 9);
  EXPECT_EQ(bvh.channel_offset(0), 0);
  EXPECT_EQ(bvh.channel_offset(1), 6);
  EXPECT_EQ(bvh.channel_offset(2), 9);
}

TEST(BvhFile, ViewsOneFrameRow) {
  BvhFile bvh = three_joints();
  ASSERT_EQ(bvh.frame(1).size(), 9u);
  EXPECT_EQ(bvh.frame(1)[0], 9);
  bvh.frame(1)[8] = -1;
  EXPECT_EQ(bvh.values[17], -1);
}

TEST(BvhFile, GivesRateAndDuration) {
  const BvhFile bvh = three_joints();
  // Within 4 ulps: 1 / 0.025 and 2 · 0.025, one rounding each.
  EXPECT_DOUBLE_EQ(bvh.fps(), 40);
  EXPECT_DOUBLE_EQ(bvh.duration(), 0.05);
}

TEST(BvhFile, AcceptsAParsedFile) {
  EXPECT_NO_THROW(check_bvh_invariants(three_joints()));
  EXPECT_NO_THROW(check_bvh_invariants(
      read_bvh(test::shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh")));
}

TEST(BvhFile, RejectsBrokenInvariants) {
  const auto broken = [](auto change) {
    BvhFile bvh = three_joints();
    change(bvh);
    return bvh;
  };
  EXPECT_THROW(check_bvh_invariants(BvhFile{}), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.joints[2].name = "Hips"; })), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.joints[2].name = "}"; })), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.joints[1].parent = 2; })), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.joints[1].channels.push_back(C::Zrotation); })),
               std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.frame_time = 0; })), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.frame_count = 3; })), std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.values[4] = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(check_bvh_invariants(broken([](BvhFile& b) { b.joints[2].end_site->x() = INFINITY; })),
               std::invalid_argument);
}

}  // namespace
}  // namespace dancepro::motion
