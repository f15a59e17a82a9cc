// The `features` tool (tools/features.cpp), run as a user runs it.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "dancepro/audio/decode.hpp"
#include "dancepro/io/npy.hpp"
#include "golden_cases.hpp"
#include "support/test_paths.hpp"
#include "wav_files.hpp"

namespace dancepro::audio {
namespace {

const std::filesystem::path kClick = test::golden_dir() / "synth_click120.wav";

struct ToolRun {
  int code;
  std::string output;
};

ToolRun features(const std::string& arguments) {
  ToolRun run;
  run.code = dancepro::test::run_command(dancepro::test::tool_path("features").string() + " " + arguments,
                                         &run.output);
  return run;
}

// A golden bands × frames array in the tool's frames × bands C order — which is the
// column-major order of the Spectrogram itself.
std::vector<float> frames_by_bands(const Spectrogram& golden) {
  return {golden.data(), golden.data() + golden.size()};
}

TEST(FeaturesTool, WritesTheExactDbAsFramesByBands) {
  DANCEPRO_REQUIRE_DECODER();
  const auto out = dancepro::test::output_dir("db") / "db.npy";
  const ToolRun run = features("--music " + kClick.string() + " --preset exact --kind db --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const io::NpyArray array = io::read_npy(out);
  EXPECT_EQ(array.dtype, io::DType::Float32);
  EXPECT_EQ(array.shape, (std::vector<std::int64_t>{181, 80}));
  const std::vector<float> ours = array.to<float>();
  const std::vector<float> golden = frames_by_bands(test::read_golden_matrix("synth_click120.exact.db.npy"));
  // The dB parity requirement, 0.01 dB (decibels_test.cpp), through the tool's float32 output.
  for (std::size_t i = 0; i < golden.size(); ++i) ASSERT_NEAR(ours[i], golden[i], 0.01) << i;
}

TEST(FeaturesTool, WritesTheOfficialNormalisedDb) {
  DANCEPRO_REQUIRE_DECODER();
  const auto out = dancepro::test::output_dir("norm") / "norm.npy";
  const ToolRun run = features("--music " + kClick.string() + " --preset official --kind norm --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const io::NpyArray array = io::read_npy(out);
  EXPECT_EQ(array.shape, (std::vector<std::int64_t>{180, 80}));
  const std::vector<float> ours = array.to<float>();
  const std::vector<float> golden = frames_by_bands(test::read_golden_matrix("synth_click120.official.norm.npy"));
  // Tolerance from the dB parity requirement ε = 0.01 dB over the clip's 80 dB range: 4ε / 80
  // (clip_normalization_test.cpp).
  for (std::size_t i = 0; i < golden.size(); ++i) ASSERT_NEAR(ours[i], golden[i], 4 * 0.01 / 80) << i;
}

TEST(FeaturesTool, WritesOnsetsAsFloat32AndBeatsAsInt64Frames) {
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("beats");
  ASSERT_EQ(features("--music " + kClick.string() + " --kind onset --out " + (dir / "o.npy").string()).code, 0);
  const ToolRun run = features("--music " + kClick.string() + " --kind beats --out " + (dir / "b.npy").string());
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("120.00 bpm"), std::string::npos) << run.output;
  const io::NpyArray onset = io::read_npy(dir / "o.npy");
  EXPECT_EQ(onset.dtype, io::DType::Float32);
  EXPECT_EQ(onset.shape, (std::vector<std::int64_t>{181}));
  const io::NpyArray beats = io::read_npy(dir / "b.npy");
  EXPECT_EQ(beats.dtype, io::DType::Int64);
  EXPECT_EQ(beats.to<std::int64_t>(), test::read_golden_frames("synth_click120.exact.beats.npy"));
}

TEST(FeaturesTool, WritesTheEncoderInputOfADance) {
  DANCEPRO_REQUIRE_DECODER();
  const auto out = dancepro::test::output_dir("clip") / "clip.npy";
  const ToolRun run = features("--music " + kClick.string() +
                           " --preset official --kind clip --frames 200 --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(io::read_npy(out).shape, (std::vector<std::int64_t>{200, 80}));
}

TEST(FeaturesTool, FpsSetsTheExactHop) {
  DANCEPRO_REQUIRE_DECODER();
  const auto out = dancepro::test::output_dir("fps") / "mel.npy";
  ASSERT_EQ(features("--music " + kClick.string() + " --fps 30 --kind mel --out " + out.string()).code, 0);
  EXPECT_EQ(io::read_npy(out).shape, (std::vector<std::int64_t>{1 + 132300 / 1470, 80}));
}

// Bad input: exit 2, one line `error: FILE: …`, no output file.
void expect_rejected(const std::filesystem::path& song, const std::string& extra = "") {
  const auto out = dancepro::test::output_dir("rejected") / "never.npy";
  const ToolRun run = features("--music " + song.string() + " --kind db --out " + out.string() + " " + extra);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("error: " + song.string() + ": ", 0), 0u) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::is_empty(out.parent_path())) << "a temporary was left behind";
}

TEST(FeaturesTool, RejectsAMissingSong) {
  DANCEPRO_REQUIRE_DECODER();
  expect_rejected(dancepro::test::output_dir("missing") / "absent.mp3");
}

TEST(FeaturesTool, RejectsACorruptOrUnsupportedFile) {
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("corrupt");
  std::ofstream(dir / "garbage.mp3", std::ios::binary) << std::string(5000, '\x7f');
  expect_rejected(dir / "garbage.mp3");
  std::ofstream(dir / "cover.jpg", std::ios::binary) << "\xff\xd8\xff\xe0 not really a picture either";
  expect_rejected(dir / "cover.jpg");
}

TEST(FeaturesTool, RejectsZeroChannelsAndZeroRate) {
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("header");
  test::write_wav(dir / "no_channels.wav", {.channels = 0}, std::vector<float>(8192, 0.1f));
  expect_rejected(dir / "no_channels.wav");
  test::write_wav(dir / "no_rate.wav", {.sample_rate = 0}, std::vector<float>(8192, 0.1f));
  expect_rejected(dir / "no_rate.wav");
}

TEST(FeaturesTool, RejectsASongTooShortForOneFrame) {
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("short");
  test::write_wav(dir / "blip.wav", {}, std::vector<float>(1000, 0.1f));  // n_fft is 2048
  expect_rejected(dir / "blip.wav");
}

TEST(FeaturesTool, RejectsNonFiniteSamples) {
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("inf");
  std::vector<float> samples(8192, 0.1f);
  samples[100] = std::numeric_limits<float>::infinity();
  test::write_wav(dir / "inf.wav", {.float32 = true}, samples);
  expect_rejected(dir / "inf.wav");
}

TEST(FeaturesTool, AnUndecodableMp3IsNotCalledMissing) {
  // Issue 16, defect 11: libsndfile's MPEG reader says "File does not exist or is not a regular
  // file" of a file that exists.
  DANCEPRO_REQUIRE_DECODER();
  const auto dir = dancepro::test::output_dir("undecodable");
  std::ofstream(dir / "tag_only.mp3", std::ios::binary)
      << std::string("ID3\x03\0\0\0\0\0\0", 10) << std::string(4000, '\0');
  const ToolRun run = features("--music " + (dir / "tag_only.mp3").string() + " --kind mel --out " +
                               (dir / "x.npy").string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("cannot decode"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("does not exist"), std::string::npos) << run.output;
}

TEST(FeaturesTool, FpsMustBeAPositiveNumber) {
  // Issue 16, defect 9: --fps 0, -30 and nan were taken as "the preset's".
  const auto out = dancepro::test::output_dir("fps0") / "never.npy";
  for (const char* fps : {"0", "-30", "nan", "inf"}) {
    SCOPED_TRACE(fps);
    const ToolRun run = features("--music " + kClick.string() + " --kind mel --fps " + fps + " --out " + out.string());
    EXPECT_EQ(run.code, 2) << run.output;
    EXPECT_EQ(run.output.rfind("error: --fps ", 0), 0u) << run.output;
    EXPECT_NE(run.output.find("must be a positive number"), std::string::npos) << run.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(FeaturesTool, ClipFramesBeyondADancesLengthAreRefusedBeforeAllocating) {
  // Issue 16, defect 4: --frames 2000000000 sized a 640 GB clip, then "out of memory".
  DANCEPRO_REQUIRE_DECODER();
  const auto out = dancepro::test::output_dir("frames") / "never.npy";
  const ToolRun run = features("--music " + kClick.string() + " --kind clip --frames 2000000000 --out " + out.string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output, "error: --frames 2000000000: a dance has 1 to 100000000 frames (the BVH reader's limit)\n");
  EXPECT_EQ(features("--music " + kClick.string() + " --kind clip --frames 0 --out " + out.string()).code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(FeaturesTool, AnUnknownFlagIsReportedBeforeAMissingRequiredOne) {
  // Issue 16, defect 11: "--out is required" hid the mistyped flag.
  const ToolRun run = features("--music " + kClick.string() + " --kindd mel");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output, "error: The following arguments were not expected: --kindd mel\n");
}

TEST(FeaturesTool, RejectsBadArgumentsWithExitTwo) {
  const auto out = dancepro::test::output_dir("args") / "never.npy";
  EXPECT_EQ(features("--music " + kClick.string() + " --kind spectrum --out " + out.string()).code, 2);
  EXPECT_EQ(features("--music " + kClick.string() + " --kind clip --out " + out.string()).code, 2);
  EXPECT_EQ(features("--music " + kClick.string() + " --set stft.hop=-3 --out " + out.string()).code, 2);
  EXPECT_EQ(features("--kind mel --out " + out.string()).code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dancepro::audio
