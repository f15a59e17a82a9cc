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

// A DTW path over 5 motion × 3 music frames; music frame 1 holds motion frames 1, 2, 3.
const align::Path kPath = {{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 2}};

TEST(TimeError, IsZeroForIdenticalIndices) {
  const std::vector<double> index = {0.0, 0.4, 2.5, 3.0};
  EXPECT_EQ(time_error(index, index), 0.0);
}

TEST(TimeError, IsTheMeanAbsoluteIndexDifference) {
  const std::vector<double> predicted = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> truth = {0.5, 1.0, 3.0, 1.0};
  // Within 4 ulps: halves and integers summed exactly, one division by 4.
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
  EXPECT_EQ(matched_motion_frames(kPath, 5, 3), (std::vector<double>{0, 2, 4}));
}

TEST(MatchedMotionFrames, FirstAndLastTakeTheColumnEnds) {
  EXPECT_EQ(matched_motion_frames(kPath, 5, 3, PathReduction::First), (std::vector<double>{0, 1, 4}));
  EXPECT_EQ(matched_motion_frames(kPath, 5, 3, PathReduction::Last), (std::vector<double>{0, 3, 4}));
}

TEST(MatchedMotionFrames, FirstAndLastFollowAHorizontalRun) {
  // Motion frame 1 held over music frames 1–3: each of those columns has one cell.
  const align::Path path = {{0, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 4}};
  EXPECT_EQ(matched_motion_frames(path, 3, 5, PathReduction::First), (std::vector<double>{0, 1, 1, 1, 2}));
  EXPECT_EQ(matched_motion_frames(path, 3, 5, PathReduction::Last), (std::vector<double>{0, 1, 1, 1, 2}));
}

TEST(MatchedMotionFrames, RejectsWhatIsNotADtwPath) {
  const align::Path gap = {{0, 0}, {2, 2}};  // skips music frame 1
  EXPECT_THROW(matched_motion_frames(gap, 3, 3), Error);
  EXPECT_THROW(matched_motion_frames(gap, 3, 3, PathReduction::First), Error);
  EXPECT_THROW(matched_motion_frames(kPath, 5, 4), Error);  // does not end in the last column
}

// On a real DTW path every column is a run of consecutive motion frames: First ≤ Mean ≤ Last,
// Mean is their midpoint, and m̂ never decreases.
TEST(MatchedMotionFrames, ColumnReductionsOfTheGoldenDtwPathAreConsistent) {
  const std::vector<std::int64_t> values =
      io::read_npy(test::shared_dir() / "golden" / "dtw" / "band_rand_200x200_r10.path.npy").to<std::int64_t>();
  align::Path path;
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) path.push_back({values[k], values[k + 1]});
  const auto mean = matched_motion_frames(path, 200, 200);
  const auto median_index = matched_motion_frames(path, 200, 200, PathReduction::Median);
  const auto first = matched_motion_frames(path, 200, 200, PathReduction::First);
  const auto last = matched_motion_frames(path, 200, 200, PathReduction::Last);
  EXPECT_EQ(mean, median_index);
  for (std::size_t j = 0; j < mean.size(); ++j) {
    EXPECT_EQ(mean[j], 0.5 * (first[j] + last[j])) << j;
    if (j > 0) {
      EXPECT_GE(first[j], last[j - 1]) << j;
    }
  }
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
    // Tolerance: a mean of |j − gt[j]| (positive, ≤ 100) over ≤ 2,878 frames in float64, in
    // numpy's pairwise order and ours: γ_2878 · 100 ≈ 3e-11 at most.
    EXPECT_NEAR(te, item["time_error"].get<double>(), 1e-9) << name;
    per_dance.push_back(te);
    frames.push_back(static_cast<std::int64_t>(gt.size()));
  }
  ASSERT_EQ(per_dance.size(), 80u);
  const auto& overall = metrics["overall"]["time_error"];
  const Summary s = summarize(per_dance);
  // Tolerance: as above, and a mean of 80 such values.
  EXPECT_NEAR(s.mean, overall["mean"].get<double>(), 1e-9);
  EXPECT_NEAR(s.min, overall["min"].get<double>(), 1e-9);
  EXPECT_NEAR(s.median, overall["median"].get<double>(), 1e-9);
  EXPECT_NEAR(s.max, overall["max"].get<double>(), 1e-9);
  EXPECT_NEAR(s.mean, 23.63, 0.005);  // DESIGN §6.7, as published there: half the last digit
  EXPECT_NEAR(pool(per_dance, frames, Pooling::Frames),
              metrics["overall"]["time_error_framepooled"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace dancepro::eval
