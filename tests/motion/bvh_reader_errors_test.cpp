// parse_bvh on malformed input: one test per case, each checking the FILE:LINE and the message.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

TEST(BvhReader, ShowsANulByteInAValueEscaped) {
  // Issue 16, defect 11: the NUL ended the printed message at "non-numeric value '".
  expect_error(replaced(kSample, "4 5 6", std::string("4 5\0" "7 6", 7)), 19,
               "non-numeric value '5\\x007' in frame 1");
  expect_error(replaced(kSample, "4 5 6", "4 caf\xe9 6"), 19, "non-numeric value 'caf\\xE9' in frame 1");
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
