#include "dancepro/eval/time_error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "dancepro/eval/summary.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

// A monotone path over 5 motion × 3 music frames; music frame 1 holds motion frames 1, 2, 3.
const std::vector<PathCell> kPath = {{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 2}};

TEST(TimeError, IsZeroForIdenticalIndices) {
  const std::vector<double> index = {0.0, 0.4, 2.5, 3.0};
  EXPECT_EQ(time_error(index, index), 0.0);
}

TEST(TimeError, IsTheMeanAbsoluteIndexDifference) {
  const std::vector<double> predicted = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> truth = {0.5, 1.0, 3.0, 1.0};
  EXPECT_DOUBLE_EQ(time_error(predicted, truth), (0.5 + 0.0 + 1.0 + 2.0) / 4);
  EXPECT_EQ(time_error_per_frame(predicted, truth), (std::vector<double>{0.5, 0.0, 1.0, 2.0}));
}

TEST(TimeError, RejectsLengthMismatchAndEmptyInput) {
  EXPECT_THROW(time_error(std::vector<double>{0, 1}, std::vector<double>{0}), Error);
  EXPECT_THROW(time_error(std::vector<double>{}, std::vector<double>{}), Error);
}

TEST(IdentityAlignment, MapsEveryMusicFrameToTheSameMotionFrame) {
  EXPECT_EQ(identity_alignment(4), (std::vector<double>{0, 1, 2, 3}));
}

TEST(MatchedMotionFrames, MeanIsTheDefaultColumnReduction) {
  EXPECT_EQ(matched_motion_frames(kPath, 3), (std::vector<double>{0, 2, 4}));
}

TEST(MatchedMotionFrames, FirstAndLastTakeTheColumnEnds) {
  EXPECT_EQ(matched_motion_frames(kPath, 3, PathReduction::First), (std::vector<double>{0, 1, 4}));
  EXPECT_EQ(matched_motion_frames(kPath, 3, PathReduction::Last), (std::vector<double>{0, 3, 4}));
}

TEST(MatchedMotionFrames, MedianDiffersFromMeanOnlyOnAGappedColumn) {
  EXPECT_EQ(matched_motion_frames(kPath, 3, PathReduction::Median), (std::vector<double>{0, 2, 4}));
  const std::vector<PathCell> gapped = {{0, 0}, {1, 0}, {5, 0}};
  EXPECT_EQ(matched_motion_frames(gapped, 1, PathReduction::Median), (std::vector<double>{1}));
  EXPECT_EQ(matched_motion_frames(gapped, 1, PathReduction::Mean), (std::vector<double>{2}));
}

TEST(MatchedMotionFrames, RejectsAMusicFrameWithoutMatch) {
  const std::vector<PathCell> path = {{0, 0}, {1, 2}};
  EXPECT_THROW(matched_motion_frames(path, 3), Error);
}

TEST(MatchedMotionFrames, RejectsACellOutsideTheMusic) {
  const std::vector<PathCell> path = {{0, 0}, {1, 1}, {2, 3}};
  EXPECT_THROW(matched_motion_frames(path, 2), Error);
}

TEST(PathCells, ReadsInterleavedMotionMusicPairs) {
  const std::vector<std::int64_t> values = {0, 0, 1, 0, 2, 1};
  const auto cells = path_cells(values);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[1].motion, 1);
  EXPECT_EQ(cells[1].music, 0);
  EXPECT_THROW(path_cells(std::vector<std::int64_t>{0, 0, 1}), Error);
}

// On a real DTW path (monotone, continuous) every column is a run of consecutive motion frames,
// so the mean and the median reductions agree and m̂ never decreases.
TEST(MatchedMotionFrames, MeanEqualsMedianOnTheGoldenDtwPath) {
  const auto array = io::read_npy(test::shared_dir() / "golden" / "dtw" / "band_rand_200x200_r10.path.npy");
  const auto cells = path_cells(array.to<std::int64_t>());
  const std::int64_t music_frames = cells.back().music + 1;
  const auto mean = matched_motion_frames(cells, music_frames, PathReduction::Mean);
  const auto median_index = matched_motion_frames(cells, music_frames, PathReduction::Median);
  EXPECT_EQ(mean, median_index);
  for (std::size_t j = 1; j < mean.size(); ++j) EXPECT_GE(mean[j], mean[j - 1]);
}

// DESIGN §6.7 reference: the untouched input (identity path) against gt_index on the 80
// amateur_val dances, per dance and over the set.
TEST(TimeError, ReproducesTheUntouchedInputReferenceOnAmateurVal) {
  const auto folder = test::shared_dir() / "data" / "amateur_val";
  std::ifstream metrics_file(folder / "metrics.json");
  const auto metrics = nlohmann::json::parse(metrics_file);
  std::vector<double> per_dance;
  std::vector<std::int64_t> frames;
  for (const auto& item : metrics["items"]) {
    const std::string name = item["name"];
    const auto gt = io::read_npy(folder / (name + ".gt_index.npy")).to<double>();
    const double te = time_error(identity_alignment(static_cast<std::int64_t>(gt.size())), gt);
    EXPECT_NEAR(te, item["time_error"].get<double>(), 1e-9) << name;
    per_dance.push_back(te);
    frames.push_back(static_cast<std::int64_t>(gt.size()));
  }
  ASSERT_EQ(per_dance.size(), 80u);
  const auto& overall = metrics["overall"]["time_error"];
  const Summary s = summarize(per_dance);
  EXPECT_NEAR(s.mean, overall["mean"].get<double>(), 1e-9);
  EXPECT_NEAR(s.min, overall["min"].get<double>(), 1e-9);
  EXPECT_NEAR(s.median, overall["median"].get<double>(), 1e-9);
  EXPECT_NEAR(s.max, overall["max"].get<double>(), 1e-9);
  EXPECT_NEAR(s.mean, 23.63, 0.005);  // DESIGN §6.7, as published there
  EXPECT_NEAR(pool(per_dance, frames, Pooling::Frames),
              metrics["overall"]["time_error_framepooled"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace dancepro::eval
