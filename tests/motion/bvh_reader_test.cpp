#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bvh_comparison.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

namespace fs = std::filesystem;

fs::path shared_bvh_dir() { return test::shared_dir() / "data/aistpp/bvh"; }
fs::path first_val_file() { return shared_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh"; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the sample";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Two joints, an End Site, two frames; the line numbers below refer to this layout.
const std::string kSample =
    "HIERARCHY\n"                                                              // 1
    "ROOT Hips\n"                                                              // 2
    "{\n"                                                                      // 3
    "\tOFFSET 0 0 0\n"                                                         // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "\tJOINT Spine\n"                                                          // 6
    "\t{\n"                                                                    // 7
    "\t\tOFFSET 0 1 0\n"                                                       // 8
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"                           // 9
    "\t\tEnd Site\n"                                                           // 10
    "\t\t{\n"                                                                  // 11
    "\t\t\tOFFSET 0 2 0\n"                                                     // 12
    "\t\t}\n"                                                                  // 13
    "\t}\n"                                                                    // 14
    "}\n"                                                                      // 15
    "MOTION\n"                                                                 // 16
    "Frames: 2\n"                                                              // 17
    "Frame Time: 0.033333\n"                                                   // 18
    "1 2 3 4 5 6 7 8 9\n"                                                      // 19
    "10 11 12 13 14 15 16 17 18\n";                                            // 20

// Expects parse_bvh(text) to throw a dancepro::Error at `line` whose message contains `fragment`.
void expect_error(const std::string& text, long line, const std::string& fragment) {
  try {
    parse_bvh(text, "sample.bvh");
    ADD_FAILURE() << "no error; expected line " << line << ": " << fragment;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "sample.bvh");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("sample.bvh:" + std::to_string(line) + ": ", 0), 0u)
        << e.what();
  }
}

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
  for (const auto& entry : fs::directory_iterator(shared_bvh_dir())) {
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

// --- malformed input: one test per case, each with its line ----------------------------------

TEST(BvhReader, RejectsAnEmptyFile) { expect_error(" \n", 1, "empty file"); }

TEST(BvhReader, RejectsAMissingHierarchyKeyword) {
  expect_error(replaced(kSample, "HIERARCHY", "HIERARCH"), 1, "expected 'HIERARCHY'");
}

TEST(BvhReader, RejectsUnbalancedBracesWhenAJointIsNotClosed) {
  expect_error(replaced(kSample, "\t}\n}\nMOTION", "\t}\nMOTION"), 15,
               "unknown keyword 'MOTION' in joint 'Hips'");
  const std::string cut = kSample.substr(0, kSample.find("\t}\n}\n"));
  expect_error(cut, 13, "unbalanced braces: the text ends inside joint 'Spine' (opened at line 6)");
}

TEST(BvhReader, RejectsUnbalancedBracesWithAnExtraClosingBrace) {
  expect_error(replaced(kSample, "}\nMOTION", "}\n}\nMOTION"), 16,
               "unbalanced braces: '}' without a matching '{'");
}

TEST(BvhReader, RejectsUnbalancedBracesWithAnExtraOpeningBrace) {
  expect_error(replaced(kSample, "\tJOINT Spine\n\t{\n", "\tJOINT Spine\n\t{\n{\n"), 8,
               "unbalanced braces: '{' without a JOINT");
}

TEST(BvhReader, RejectsAnUnknownKeyword) {
  expect_error(replaced(kSample, "\t\tOFFSET 0 1 0", "\t\tOFFSETS 0 1 0"), 8,
               "unknown keyword 'OFFSETS' in joint 'Spine'");
}

TEST(BvhReader, RejectsAnUnknownChannelName) {
  expect_error(replaced(kSample, "CHANNELS 3 Zrotation Yrotation Xrotation",
                        "CHANNELS 3 Zrotation Wrotation Xrotation"),
               9, "lists 1 of its 3 channels, then 'Wrotation', which is no channel name");
}

TEST(BvhReader, RejectsARepeatedChannel) {
  expect_error(replaced(kSample, "CHANNELS 3 Zrotation Yrotation Xrotation",
                        "CHANNELS 3 Zrotation Yrotation Zrotation"),
               9, "channel Zrotation twice");
}

TEST(BvhReader, RejectsAnAbsurdChannelCount) {
  expect_error(replaced(kSample, "CHANNELS 3 Zrotation", "CHANNELS 300 Zrotation"), 9,
               "absurd channel count");
}

TEST(BvhReader, RejectsAnAbsurdFrameCount) {
  expect_error(replaced(kSample, "Frames: 2", "Frames: 99999999999"), 17, "absurd frame count");
  expect_error(replaced(kSample, "Frames: 2", "Frames: 99999999999999999999999"), 17,
               "absurd frame count");
  expect_error(replaced(kSample, "Frames: 2", "Frames: -2"), 17, "absurd frame count");
}

TEST(BvhReader, RejectsAJointWithoutOffsetOrChannels) {
  expect_error(replaced(kSample, "\t\tOFFSET 0 1 0\n", ""), 9, "joint 'Spine' has no OFFSET");
  expect_error(replaced(kSample, "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n", ""), 9,
               "joint 'Spine' has no CHANNELS before End Site");
}

TEST(BvhReader, RejectsAnEmptyHierarchy) {
  expect_error("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n", 2, "empty hierarchy");
}

TEST(BvhReader, RejectsDuplicateJointNames) {
  expect_error(replaced(kSample, "JOINT Spine", "JOINT Hips"), 6,
               "duplicate joint name 'Hips' (first at line 2)");
}

TEST(BvhReader, RejectsFewerValuesThanChannels) {
  expect_error(replaced(kSample, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8"), 19,
               "frame 1 of 2 has 8 values, expected 9");
}

TEST(BvhReader, RejectsMoreValuesThanChannels) {
  expect_error(replaced(kSample, "10 11 12 13 14 15 16 17 18", "10 11 12 13 14 15 16 17 18 19"), 20,
               "frame 2 of 2 has more than 9 values");
}

TEST(BvhReader, RejectsATruncatedMotionBlock) {
  // A real file cut in the middle of its 301st frame line.
  const std::string text = read_text(first_val_file());
  std::size_t at = text.find("Frame Time:");
  for (int line = 0; line < 301; ++line) at = text.find('\n', at) + 1;
  const std::string cut = text.substr(0, at + 200);
  try {
    parse_bvh(cut, "cut.bvh");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 159 + 301);
    EXPECT_NE(e.message().find("truncated MOTION block: the text ends inside frame 301 of 720"),
              std::string::npos)
        << e.what();
  }
}

TEST(BvhReader, RejectsATruncatedMotionHeader) {
  expect_error(kSample.substr(0, kSample.find("Frames:")), 16, "truncated MOTION block: no 'Frames:'");
  expect_error(kSample.substr(0, kSample.find("Frame Time:")), 17,
               "truncated MOTION block: no 'Frame Time:'");
  expect_error(kSample.substr(0, kSample.find("MOTION")), 15, "the text ends before the MOTION block");
}

TEST(BvhReader, RejectsFewerFrameLinesThanFramesSays) {
  expect_error(replaced(kSample, "Frames: 2", "Frames: 3"), 20,
               "Frames count mismatch: 'Frames: 3' (line 17) but the MOTION block has 2 frame lines");
}

TEST(BvhReader, RejectsMoreFrameLinesThanFramesSays) {
  expect_error(replaced(kSample, "Frames: 2", "Frames: 1"), 20,
               "Frames count mismatch: more frame lines than 'Frames: 1' (line 17)");
}

TEST(BvhReader, RejectsNotANumber) {
  expect_error(replaced(kSample, "10 11 12", "10 nan 12"), 20, "non-finite value 'nan' in frame 2");
}

TEST(BvhReader, RejectsInfinity) {
  expect_error(replaced(kSample, "10 11 12", "10 -inf 12"), 20, "non-finite value '-inf'");
  expect_error(replaced(kSample, "10 11 12", "10 1e999 12"), 20, "value '1e999' out of range");
  expect_error(replaced(kSample, "OFFSET 0 2 0", "OFFSET 0 inf 0"), 12,
               "non-finite value 'inf' in End Site OFFSET of joint 'Spine'");
}

TEST(BvhReader, RejectsNonNumericTokens) {
  expect_error(replaced(kSample, "4 5 6", "4 five 6"), 19, "non-numeric value 'five' in frame 1");
  expect_error(replaced(kSample, "4 5 6", "4 5,0 6"), 19, "non-numeric value '5,0'");
  expect_error(replaced(kSample, "4 5 6", "4 +-5 6"), 19, "non-numeric value '+-5'");
  expect_error(replaced(kSample, "OFFSET 0 1 0", "OFFSET 0 x 0"), 8,
               "expected a number in OFFSET of joint 'Spine', found 'x'");
}

TEST(BvhReader, RejectsZeroFrameTime) {
  expect_error(replaced(kSample, "Frame Time: 0.033333", "Frame Time: 0"), 18,
               "Frame Time must be > 0, found '0'");
}

TEST(BvhReader, RejectsNegativeFrameTime) {
  expect_error(replaced(kSample, "Frame Time: 0.033333", "Frame Time: -0.01"), 18,
               "Frame Time must be > 0, found '-0.01'");
}

TEST(BvhReader, RejectsFramesWithoutChannels) {
  std::string text = replaced(kSample, "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",
                              "CHANNELS 0");
  text = replaced(text, "CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 0");
  expect_error(text, 17, "'Frames: 2' (line 17) but the hierarchy has no channels");
}

TEST(BvhReader, RejectsValuesOnTheFrameTimeLine) {
  expect_error(replaced(kSample, "Frame Time: 0.033333\n", "Frame Time: 0.033333 1 2 3 4 5 6 7 8 9\n"),
               18, "unexpected '1' after Frame Time");
}

TEST(BvhReader, NamesTheFileWhenItCannotBeOpened) {
  const fs::path missing = test::output_dir("missing") / "absent.bvh";
  try {
    read_bvh(missing);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(e.message().find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace dancepro::motion
