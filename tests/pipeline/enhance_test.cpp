// The pipeline on one validation dance: what each mode keeps and changes, frame rates, the
// length rule, and the inputs it refuses.
#include "dancepro/pipeline/enhance.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "dancepro/eval/pose_error.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/pipeline/enhance_outputs.hpp"
#include "pipeline_fixtures.hpp"
#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

using testing::frame_distance;
using testing::positions;
using testing::shipped_enhancer;
using testing::val_inputs;

EnhanceResult run_mode(const motion::BvhFile& bvh, EnhanceMode mode, const audio::Audio& song = val_inputs().song,
                  double offset = 0) {
  EnhanceOptions options;
  options.mode = mode;
  options.music_offset_s = offset;
  return shipped_enhancer().enhance(bvh, "dance.bvh", song, "song.mp3", options);
}

// The error message of a run that must fail.
std::string failure(const motion::BvhFile& bvh, const audio::Audio& song, double offset = 0) {
  try {
    run_mode(bvh, EnhanceMode::Full, song, offset);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return "";
}

TEST(Enhance, EveryModeIsReadBackFromItsName) {
  for (const EnhanceMode mode : {EnhanceMode::Full, EnhanceMode::Align, EnhanceMode::Spatial})
    EXPECT_EQ(parse_mode(mode_name(mode)), mode) << mode_name(mode);
  EXPECT_EQ(mode_names(" | ", " | "), "full | align | spatial");
  try {
    parse_mode("Full");
    ADD_FAILURE() << "a spelling with a capital was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--mode: expected full, align or spatial, got 'Full'");
  }
}

TEST(Enhance, TheOutputHasTheInputsLayoutLengthAndFrameTime) {
  const motion::BvhFile& input = val_inputs().bvh;
  const EnhanceResult result = run_mode(input, EnhanceMode::Full);
  testing::expect_same_layout(result.bvh, input);
  EXPECT_EQ(result.bvh.frame_count, input.frame_count);
  EXPECT_EQ(result.bvh.frame_time, input.frame_time);
  EXPECT_EQ(result.alignment.size(), static_cast<std::size_t>(input.frame_count));
  EXPECT_EQ(result.network_frames, input.frame_count);  // 0.016667 s frames are the networks' 60 fps
  for (const double v : result.bvh.values) ASSERT_TRUE(std::isfinite(v));
  // The alignment runs forward through the dance, inside it.
  EXPECT_GE(result.alignment.front(), 0);
  EXPECT_LE(result.alignment.back(), static_cast<double>(input.frame_count - 1));
  for (std::size_t i = 1; i < result.alignment.size(); ++i) ASSERT_GE(result.alignment[i], result.alignment[i - 1]);
  EXPECT_FALSE(result.music_beats.empty());
  EXPECT_EQ(result.beats.size(), result.music_beats.size());
}

TEST(Enhance, TheSameInputsGiveTheSameOutput) {
  const EnhanceResult a = run_mode(val_inputs().bvh, EnhanceMode::Full);
  const EnhanceResult b = run_mode(val_inputs().bvh, EnhanceMode::Full);
  EXPECT_EQ(a.bvh.values, b.bvh.values);
  EXPECT_EQ(a.alignment, b.alignment);
}

TEST(Enhance, AlignModeShowsTheInputsPosesRetimed) {
  const motion::BvhFile& input = val_inputs().bvh;
  const EnhanceResult result = run_mode(input, EnhanceMode::Align);
  const auto in = positions(input);
  const auto out = positions(result.bvh);
  const int joints = input.joint_count();
  int whole = 0;
  for (std::size_t i = 0; i < result.alignment.size(); ++i) {
    const double source = result.alignment[i];
    if (source != std::floor(source)) continue;
    ++whole;
    // Euler angles → quaternions → Euler angles → FK: float64 round-off on ~20-unit positions.
    ASSERT_LT(frame_distance(out, static_cast<int>(i), in, static_cast<int>(source), joints), 1e-9) << "frame " << i;
  }
  EXPECT_GT(whole, input.frame_count / 4);
  // The timing did change.
  double shift = 0;
  for (std::size_t i = 0; i < result.alignment.size(); ++i) shift += std::abs(result.alignment[i] - static_cast<double>(i));
  EXPECT_GT(shift / static_cast<double>(result.alignment.size()), 1.0);
}

double largest_shift(const EnhanceResult& result) {
  double largest = 0;
  for (std::size_t i = 0; i < result.alignment.size(); ++i)
    largest = std::max(largest, std::abs(result.alignment[i] - static_cast<double>(i)));
  return largest;
}

TEST(Enhance, TheBandBoundsHowFarTheAlignmentMovesAFrame) {
  const motion::BvhFile& input = val_inputs().bvh;  // 60 fps: output frames are network frames
  EnhanceOptions options;
  options.mode = EnhanceMode::Align;
  const double free_shift = largest_shift(shipped_enhancer().enhance(input, "dance.bvh", val_inputs().song, "song.mp3", options));
  // Half the free path's largest shift, so that the band has something to bound.
  const int band = static_cast<int>(free_shift / 2);
  ASSERT_GE(band, 2) << "the free path hardly moves; this dance cannot test the band";
  options.band_s = band / kNetworkFps;
  const double banded_shift = largest_shift(shipped_enhancer().enhance(input, "dance.bvh", val_inputs().song, "song.mp3", options));
  // Every cell of a column is within the band, so is their mean (exact in float64 for these sizes).
  EXPECT_LE(banded_shift, band);
  EXPECT_GT(banded_shift, 0);
  options.band_s = -1;
  EXPECT_THROW(shipped_enhancer().enhance(input, "dance.bvh", val_inputs().song, "song.mp3", options), Error);
}

// The shipped networks with the enhancement network's `model.alignment` set to `kind`, as an
// ablation's model file says it (the weights do not matter for how the dance is warped).
Enhancer variant_enhancer(const std::string& kind) {
  Models models = load_models(default_model_dir(), true, true, c10::Device(c10::kCPU));
  models.enhance->config.alignment = kind;
  return Enhancer(std::move(models), c10::Device(c10::kCPU));
}

TEST(Enhance, AModelTrainedWithoutAlignmentKeepsTheDancesTiming) {
  const EnhanceResult result =
      variant_enhancer("none").enhance(val_inputs().bvh, "dance.bvh", val_inputs().song, "song.mp3", {});
  for (std::size_t i = 0; i < result.alignment.size(); ++i) ASSERT_EQ(result.alignment[i], static_cast<double>(i));
}

TEST(Enhance, APlotOfARunWithoutAlignmentIsRefusedBeforeAnythingIsWritten) {
  const std::filesystem::path dir = test::output_dir("enhance_plot_without_alignment");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const testing::ValInputs& v = val_inputs();
  OutputPaths paths;
  paths.bvh = dir / "out.bvh";
  paths.report = dir / "out.json";
  paths.plot = dir / "out.svg";
  const ReportContext context;
  EnhanceOptions options;
  EXPECT_THROW(enhance_to_files(variant_enhancer("none"), v.files.bvh, v.files.song, options, paths, context), Error);
  options.mode = EnhanceMode::Spatial;
  EXPECT_THROW(enhance_to_files(shipped_enhancer(), v.files.bvh, v.files.song, options, paths, context), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(Enhance, AModelTrainedWithoutDtwIsWarpedByEachMusicFramesBestMatch) {
  EnhanceOptions options;
  options.keep_affinity = true;
  const EnhanceResult result =
      variant_enhancer("best_match").enhance(val_inputs().bvh, "dance.bvh", val_inputs().song, "song.mp3", options);
  const torch::Tensor& affinity = result.affinity;
  ASSERT_TRUE(affinity.defined());
  const int frames = result.network_frames;
  bool backwards = false;
  for (int j = 0; j < frames; ++j) {
    // The frame shown is a whole frame of the column's smallest affinity distance.
    const auto column = affinity.select(1, j);
    ASSERT_EQ(result.matched[j], std::floor(result.matched[j])) << "music frame " << j;
    ASSERT_EQ(column[static_cast<std::int64_t>(result.matched[j])].item<float>(), column.min().item<float>())
        << "music frame " << j;
    if (j > 0 && result.matched[j] < result.matched[j - 1]) backwards = true;
  }
  // Not a DTW path in disguise: somewhere the matches go back in time.
  EXPECT_TRUE(backwards);
}

// On an amateur copy (of val dance 0, with that dance's song): the shipped network leaves a
// professional dance all but untouched (AProfessionalDance… below), so the poses it changes are
// an amateur's.
TEST(Enhance, SpatialModeKeepsTheTimingAndChangesThePoses) {
  const motion::BvhFile input =
      motion::read_bvh(test::amateur_val_bvh_dir() / (val_inputs().files.name + "_1.bvh"));
  const EnhanceResult result = run_mode(input, EnhanceMode::Spatial);
  for (std::size_t i = 0; i < result.alignment.size(); ++i) ASSERT_EQ(result.alignment[i], static_cast<double>(i));
  EXPECT_FALSE(result.affinity.defined());
  const auto in = positions(input);
  const auto out = positions(result.bvh);
  double moved = 0;
  for (int t = 0; t < input.frame_count; ++t) moved = std::max(moved, frame_distance(out, t, in, t, input.joint_count()));
  EXPECT_GT(moved, 0.1);
  // The root track is the input's.
  const motion::Motion a = motion::motion_from_bvh(input), b = motion::motion_from_bvh(result.bvh);
  for (int t = 0; t < a.frames; ++t) ASSERT_LT((a.root_positions[t] - b.root_positions[t]).norm(), 1e-9);
}

TEST(Enhance, ACaptureAt120FpsIsAlignedAsAt60AndWrittenAt120) {
  const motion::BvhFile& input = val_inputs().bvh;
  const motion::BvhFile fast = test::at_rate(input, 120);
  const EnhanceResult at60 = run_mode(input, EnhanceMode::Align);
  const EnhanceResult at120 = run_mode(fast, EnhanceMode::Align);
  EXPECT_EQ(at120.bvh.frame_count, fast.frame_count);
  EXPECT_EQ(at120.bvh.frame_time, fast.frame_time);
  EXPECT_EQ(at120.network_frames, input.frame_count);  // every second frame is the 60 fps dance
  // Even frames are the 60 fps frames: the same path, in 120 fps frames.
  for (std::size_t k = 0; k < at60.alignment.size(); ++k) ASSERT_DOUBLE_EQ(at120.alignment[2 * k], 2 * at60.alignment[k]);
}

TEST(Enhance, EveryCommonFrameRateIsWrittenBackAtItsRate) {
  const motion::BvhFile& input = val_inputs().bvh;
  for (const double fps : {24.0, 25.0, 30.0, 50.0, 100.0}) {
    const motion::BvhFile file = test::at_rate(input, fps);
    const EnhanceResult result = run_mode(file, EnhanceMode::Full);
    EXPECT_EQ(result.bvh.frame_count, file.frame_count) << fps;
    EXPECT_EQ(result.bvh.frame_time, file.frame_time) << fps;
    // The networks saw the dance at 60 fps for the same duration.
    EXPECT_NEAR(result.network_frames, std::floor((file.frame_count - 1) * 60 / fps) + 1, 1) << fps;
    for (const double v : result.bvh.values) ASSERT_TRUE(std::isfinite(v)) << fps;
  }
}

TEST(Enhance, TheSongIsTakenFromTheOffsetForTheDancesDuration) {
  const testing::ValInputs& v = val_inputs();
  const double spare = v.song.duration_seconds() - v.bvh.duration();
  ASSERT_GT(spare, 1.0);
  const EnhanceResult shifted = run_mode(v.bvh, EnhanceMode::Align, v.song, 1.0);
  const EnhanceResult start = run_mode(v.bvh, EnhanceMode::Align, v.song, 0.0);
  // The beats are the song's, moved by one second (60 frames) of the dance.
  ASSERT_FALSE(shifted.music_beats.empty());
  std::size_t moved = 0;
  for (const int b : shifted.music_beats)
    moved += std::find(start.music_beats.begin(), start.music_beats.end(), b + 60) != start.music_beats.end();
  EXPECT_GT(moved, shifted.music_beats.size() * 3 / 4);
  EXPECT_NE(shifted.alignment, start.alignment);
}

TEST(Enhance, ASongShorterThanTheDanceFromTheOffsetIsRefused) {
  const testing::ValInputs& v = val_inputs();
  audio::Audio short_song = v.song;
  short_song.samples.resize(static_cast<std::size_t>((v.bvh.duration() - 1) * v.song.sample_rate));
  EXPECT_NE(failure(v.bvh, short_song).find("shorter than the dance"), std::string::npos);
  const double spare = v.song.duration_seconds() - v.bvh.duration();
  EXPECT_NE(failure(v.bvh, v.song, spare + 0.5).find("shorter than the dance"), std::string::npos);
  EXPECT_NE(failure(v.bvh, v.song, -1).find("--music-offset"), std::string::npos);
  // Within a frame of the dance's end is enough (the last frame's music is silence-padded).
  audio::Audio just = v.song;
  just.samples.resize(static_cast<std::size_t>((v.bvh.duration() - 0.5 * v.bvh.frame_time) * v.song.sample_rate));
  EXPECT_NO_THROW(run_mode(v.bvh, EnhanceMode::Align, just));
}

TEST(Enhance, ASilentSongIsRefused) {
  audio::Audio silence = val_inputs().song;
  std::fill(silence.samples.begin(), silence.samples.end(), 0.0f);
  EXPECT_NE(failure(val_inputs().bvh, silence).find("silent"), std::string::npos);
}

TEST(Enhance, ASkeletonWithoutLegsNamesTheMissingRoles) {
  const motion::BvhFile legless =
      test::keep_joints(val_inputs().bvh, {"Hips", "Spine", "Spine1", "Neck1", "Head", "LeftArm", "LeftForeArm", "LeftHand",
                                           "RightArm", "RightForeArm", "RightHand"});
  const std::string message = failure(legless, val_inputs().song);
  EXPECT_NE(message.find("dance.bvh"), std::string::npos) << message;
  EXPECT_NE(message.find("docs/skeletons.md"), std::string::npos) << message;
}

TEST(Enhance, AModeWhoseNetworkIsNotLoadedIsAnError) {
  const Enhancer aligner(load_models(default_model_dir(), true, false, c10::Device(c10::kCPU)), c10::Device(c10::kCPU));
  EnhanceOptions options;
  options.mode = EnhanceMode::Full;
  EXPECT_THROW(aligner.enhance(val_inputs().bvh, "d", val_inputs().song, "s", options), Error);
  options.mode = EnhanceMode::Align;
  EXPECT_NO_THROW(aligner.enhance(val_inputs().bvh, "d", val_inputs().song, "s", options));
}

// The paper's Fig. 6: a professional dance enhanced with its own song should stay close to itself —
// measured over the 20 validation dances as the PoseError (DESIGN §6.7 default: root-centred, the 20
// non-root canonical joints) of the output against the input. The shipped models move them by
// 0.826 (docs/training.md §5), all of it the alignment network's path (it strays 4.3 frames from
// the identity; the enhancement network alone moves them 0.010), still short of issue 15's aim of
// ≤ 0.5; this pins the shipped models' value, to be updated with them.
TEST(Enhance, AProfessionalDanceWithItsOwnSongStaysCloseToItself) {
  double sum = 0;
  for (int i = 0; i < 20; ++i) {
    const testing::ValInputs& v = testing::val_inputs(i);
    const EnhanceResult result = run_mode(v.bvh, EnhanceMode::Full, v.song);
    const motion::Motion in = motion::motion_from_bvh(v.bvh), out = motion::motion_from_bvh(result.bvh);
    const std::vector<int> joints(result.rig.canonical.begin() + 1, result.rig.canonical.end());
    sum += eval::pose_error(motion::root_relative_positions(out), motion::root_relative_positions(in),
                            in.joint_count(), joints);
  }
  const double mean = sum / 20;
  RecordProperty("professional_self_pose_error", std::to_string(mean));
  // A DTW path moves with the last bits of the affinity, which differ between CPUs' kernels.
  EXPECT_NEAR(mean, 0.8262, 0.01);
}

TEST(Enhance, TheDefaultOutputIsBesideTheInputAndNeverTheInput) {
  EXPECT_EQ(default_output_path("a/b.bvh"), std::filesystem::path("a/b.enhanced.bvh"));
}

}  // namespace
}  // namespace dancepro::pipeline
