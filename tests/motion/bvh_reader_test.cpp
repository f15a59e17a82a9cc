// parse_bvh and read_bvh on what the format allows; malformed input is bvh_reader_errors_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "bvh_comparison.hpp"
#include "bvh_samples.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

namespace fs = std::filesystem;
using test::first_val_file;
using test::kSample;
using test::read_text;
using test::replaced;

// --- real files ---------------------------------------------------------------------------

TEST(BvhReader, ReadsTheAistppHierarchy) {
  const BvhFile bvh = read_bvh(first_val_file());
  // DESIGN §4.1: 27 joints, CMU-style names and these parents, in file order.
  const std::vector<std::string> names = {
      "Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RHipJoint",
      "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "LowerBack", "Spine", "Spine1",
      "Neck", "Neck1", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
      "LeftHandIndex1", "RightShoulder", "RightArm", "RightForeArm", "RightHand",
      "RightHandIndex1"};
  const std::vector<int> parents = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,  0,  11, 12,
                                    13, 14, 15, 13, 17, 18, 19, 20, 13, 22, 23, 24, 25};
  ASSERT_EQ(bvh.joint_count(), 27);
  for (int j = 0; j < 27; ++j) {
    EXPECT_EQ(bvh.joints[j].name, names[j]);
    EXPECT_EQ(bvh.joints[j].parent, parents[j]) << names[j];
  }
  using C = ChannelType;
  EXPECT_EQ(bvh.joints[0].channels, (std::vector<C>{C::Xposition, C::Yposition, C::Zposition,
                                                     C::Zrotation, C::Yrotation, C::Xrotation}));
  for (int j = 1; j < 27; ++j)
    EXPECT_EQ(bvh.joints[j].channels, (std::vector<C>{C::Zrotation, C::Yrotation, C::Xrotation}));
  EXPECT_EQ(bvh.joints[2].offset, Eigen::Vector3d(1.8, -1.4, 0.085));
  EXPECT_EQ(bvh.joints[0].offset, Eigen::Vector3d(-3.95883, 18.904, 13.2082));
  std::vector<std::string> with_end_site;
  for (const BvhJoint& joint : bvh.joints)
    if (joint.end_site) with_end_site.push_back(joint.name);
  EXPECT_EQ(with_end_site, (std::vector<std::string>{"LeftToeBase", "RightToeBase", "Head",
                                                     "LeftHandIndex1", "RightHandIndex1"}));
}

TEST(BvhReader, ReadsTheAistppMotionBlock) {
  const BvhFile bvh = read_bvh(first_val_file());
  EXPECT_EQ(bvh.frame_count, 720);
  EXPECT_EQ(bvh.frame_time, 0.016667);
  ASSERT_EQ(bvh.channel_count(), 6 + 26 * 3);
  ASSERT_EQ(bvh.values.size(), 720u * 84);
  // The first three and the last value of the file, as printed in it.
  EXPECT_EQ(bvh.frame(0)[0], -1.479270);
  EXPECT_EQ(bvh.frame(0)[1], 16.935950);
  EXPECT_EQ(bvh.frame(0)[2], 0.017920);
  EXPECT_EQ(bvh.values.back(), 0.084380);
}

TEST(BvhReader, ReadsEveryValAndTestFile) {
  std::int64_t frames = 0;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(test::shared_bvh_dir())) {
    if (entry.path().extension() != ".bvh") continue;
    const BvhFile bvh = read_bvh(entry.path());
    EXPECT_EQ(bvh.joint_count(), 27) << entry.path();
    EXPECT_GE(bvh.frame_count, 426) << entry.path();
    EXPECT_LE(bvh.frame_count, 720) << entry.path();
    frames += bvh.frame_count;
    ++files;
  }
  EXPECT_EQ(files, 40);
  EXPECT_EQ(frames, 22'516);  // DESIGN §3.1
}

TEST(BvhReader, AcceptsCrlfLineEnds) {
  const std::string lf = read_text(first_val_file());
  std::string crlf;
  for (const char c : lf) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const BvhFile a = parse_bvh(lf);
  const BvhFile b = parse_bvh(crlf);
  EXPECT_TRUE(test::same_hierarchy(a, b));
  EXPECT_EQ(a.values, b.values);
}

// --- what the format allows -----------------------------------------------------------------

TEST(BvhReader, ReadsEachEulerOrder) {
  using C = ChannelType;
  const std::array<std::array<C, 3>, 6> orders = {{{C::Xrotation, C::Yrotation, C::Zrotation},
                                                   {C::Xrotation, C::Zrotation, C::Yrotation},
                                                   {C::Yrotation, C::Xrotation, C::Zrotation},
                                                   {C::Yrotation, C::Zrotation, C::Xrotation},
                                                   {C::Zrotation, C::Xrotation, C::Yrotation},
                                                   {C::Zrotation, C::Yrotation, C::Xrotation}}};
  for (const auto& order : orders) {
    std::string names;
    for (const C c : order) {
      names += ' ';
      names += channel_name(c);
    }
    const BvhFile bvh =
        parse_bvh(replaced(kSample, "CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 3" + names));
    EXPECT_EQ(bvh.joints[1].channels, std::vector<C>(order.begin(), order.end())) << names;
  }
}

TEST(BvhReader, ReadsPositionAndRotationChannelsInAnyOrder) {
  const BvhFile bvh = parse_bvh(replaced(
      kSample, "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",
      "CHANNELS 6 Yrotation Zposition Xrotation Xposition Zrotation Yposition"));
  using C = ChannelType;
  EXPECT_EQ(bvh.joints[0].channels, (std::vector<C>{C::Yrotation, C::Zposition, C::Xrotation,
                                                     C::Xposition, C::Zrotation, C::Yposition}));
  EXPECT_EQ(bvh.frame(1)[3], 13);
}

TEST(BvhReader, ReadsTheSampleHierarchyAndFrames) {
  const BvhFile bvh = parse_bvh(kSample);
  ASSERT_EQ(bvh.joint_count(), 2);
  EXPECT_EQ(bvh.joints[1].parent, 0);
  EXPECT_EQ(bvh.joints[1].offset, Eigen::Vector3d(0, 1, 0));
  ASSERT_TRUE(bvh.joints[1].end_site.has_value());
  EXPECT_EQ(*bvh.joints[1].end_site, Eigen::Vector3d(0, 2, 0));
  EXPECT_FALSE(bvh.joints[0].end_site.has_value());
  EXPECT_EQ(bvh.frame_time, 0.033333);
  EXPECT_EQ(bvh.values, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
                                             16, 17, 18}));
}

TEST(BvhReader, AcceptsTabsAndRunsOfSpaces) {
  std::string text = replaced(kSample, "OFFSET 0 1 0", " OFFSET \t 0   1\t\t0  ");
  text = replaced(text, "1 2 3 4 5 6 7 8 9", "\t1  2\t3 4 5 6 7 8 9 \t");
  const BvhFile bvh = parse_bvh(text);
  EXPECT_EQ(bvh.joints[1].offset, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(bvh.frame(0)[2], 3);
}

TEST(BvhReader, AcceptsExponentNotationAndALeadingPlus) {
  const BvhFile bvh =
      parse_bvh(replaced(kSample, "1 2 3 4 5 6 7 8 9", "1e-3 -2.5E+2 +3 .5 5. 6e0 7 8 9"));
  EXPECT_EQ(bvh.frame(0)[0], 1e-3);
  EXPECT_EQ(bvh.frame(0)[1], -250);
  EXPECT_EQ(bvh.frame(0)[2], 3);
  EXPECT_EQ(bvh.frame(0)[3], 0.5);
  EXPECT_EQ(bvh.frame(0)[4], 5);
}

TEST(BvhReader, AcceptsAMissingFinalNewline) {
  std::string text = kSample;
  text.pop_back();
  EXPECT_EQ(parse_bvh(text).values, parse_bvh(kSample).values);
}

TEST(BvhReader, AcceptsBlankLinesAndAByteOrderMark) {
  std::string text = "\xEF\xBB\xBF" + replaced(kSample, "10 11 12", "\n  \n10 11 12") + "\n\n";
  EXPECT_EQ(parse_bvh(text).values, parse_bvh(kSample).values);
}

TEST(BvhReader, AcceptsKeywordsInAnyCase) {
  std::string text = replaced(kSample, "End Site", "end site");
  text = replaced(text, "CHANNELS 3 Zrotation", "channels 3 ZROTATION");
  EXPECT_EQ(parse_bvh(text).joints[1].channels.front(), ChannelType::Zrotation);
}

TEST(BvhReader, ReadsSeveralRootsAndJointsWithoutChannels) {
  const std::string second_root =
      "ROOT Prop\n{\n\tOFFSET 1 2 3\n\tCHANNELS 0\n\tEnd Site\n\t{\n\t\tOFFSET 0 0 1\n\t}\n}\nMOTION";
  const BvhFile bvh = parse_bvh(replaced(kSample, "MOTION", second_root));
  ASSERT_EQ(bvh.joint_count(), 3);
  EXPECT_EQ(bvh.joints[2].parent, -1);
  EXPECT_TRUE(bvh.joints[2].channels.empty());
  EXPECT_EQ(bvh.channel_count(), 9);
}

TEST(BvhReader, ReadsAFileWithNoFrames) {
  std::string text = kSample.substr(0, kSample.find("1 2 3"));
  const BvhFile bvh = parse_bvh(replaced(text, "Frames: 2", "Frames: 0"));
  EXPECT_EQ(bvh.frame_count, 0);
  EXPECT_TRUE(bvh.values.empty());
}

}  // namespace
}  // namespace dancepro::motion
