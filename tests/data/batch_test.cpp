#include "dancepro/data/batch.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <set>

#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"
#include "synthetic_dances.hpp"

namespace dancepro::data {
namespace {

const TrainingSet& small_set() {
  static const TrainingSet set = prepare_training_set(synthetic::dance_set({300, 520, 410}, 2, 7), 1);
  return set;
}

TEST(Batch, AnEpochVisitsEveryExampleOnce) {
  const auto batches = epoch_batches(3, 5, 23, 4);
  ASSERT_EQ(batches.size(), 6u);  // 5 full batches and a last one of 3, kept
  EXPECT_EQ(batches.back().size(), 3u);
  std::set<int> seen;
  for (const auto& b : batches) seen.insert(b.begin(), b.end());
  EXPECT_EQ(seen.size(), 23u);
  EXPECT_EQ(*seen.rbegin(), 22);
}

TEST(Batch, OrderDependsOnSeedAndEpochOnly) {
  EXPECT_EQ(epoch_batches(3, 5, 50, 8), epoch_batches(3, 5, 50, 8));
  EXPECT_NE(epoch_batches(3, 5, 50, 8), epoch_batches(3, 6, 50, 8));
  EXPECT_NE(epoch_batches(3, 5, 50, 8), epoch_batches(4, 5, 50, 8));
}

TEST(Batch, CropsStayInsideAndAreReproducible) {
  std::set<int> starts;
  for (int epoch = 0; epoch < 50; ++epoch) {
    const CropWindow w = crop_window(1000, 300, true, 9, epoch, 2);
    EXPECT_EQ(w.length, 300);
    EXPECT_GE(w.start, 0);
    EXPECT_LE(w.start, 700);
    EXPECT_EQ(w.start, crop_window(1000, 300, true, 9, epoch, 2).start);
    starts.insert(w.start);
  }
  EXPECT_GT(starts.size(), 30u);
  EXPECT_EQ(crop_window(1000, 300, false, 9, 4, 2).start, 0);
  EXPECT_EQ(crop_window(250, 300, true, 9, 4, 2).length, 250);  // fits: the whole pair
}

TEST(Batch, TensorsAreChannelFirstWindowsOfThePair) {
  const TrainingSet& set = small_set();
  const std::vector<int> examples = {3, 0};
  const std::vector<CropWindow> windows = {{100, 256}, {0, 256}};
  BatchRequest request = align_request(320);
  request.enhance = true;
  const Batch b = make_batch(set, examples, windows, request);
  EXPECT_EQ(b.motion_features.sizes(), (std::vector<std::int64_t>{2, 126, 320}));
  EXPECT_EQ(b.music.sizes(), (std::vector<std::int64_t>{2, 80, 320}));
  EXPECT_EQ(b.amateur_directions.sizes(), (std::vector<std::int64_t>{2, 60, 320}));
  EXPECT_EQ(b.alignment.sizes(), (std::vector<std::int64_t>{2, 40, 40}));
  EXPECT_EQ(b.real_frames, 512);
  EXPECT_FALSE(b.padding[0][255].item<bool>());
  EXPECT_TRUE(b.padding[0][256].item<bool>());
  const auto& copy = set.dances.amateurs[3];
  const auto& pro = set.dances.professionals[copy.professional];
  for (int t : {0, 17, 255}) {
    for (int c : {0, 31, 59}) {
      EXPECT_EQ(b.amateur_directions[0][c][t].item<float>(), copy.directions[(100 + t) * 60 + c]);
      EXPECT_EQ(b.professional_directions[0][c][t].item<float>(), pro.directions[(100 + t) * 60 + c]);
    }
    EXPECT_EQ(b.motion_features[0][125][t].item<float>(), set.motion_features[3][(100 + t) * 126 + 125]);
    EXPECT_EQ(b.music[0][7][t].item<float>(), set.music[copy.professional][(100 + t) * 80 + 7]);
  }
  EXPECT_EQ(b.amateur_directions[0].narrow(1, 256, 64).abs().sum().item<float>(), 0.0f);  // padding is zero
  EXPECT_EQ(b.bone_lengths[1][13].item<float>(), pro.bone_lengths[13]);
}

TEST(Batch, AnchorsAreCroppedIntoTheWindow) {
  const TrainingSet& set = small_set();
  const std::vector<int> examples = {2};
  const std::vector<CropWindow> windows = {{150, 200}};
  const Batch b = make_batch(set, examples, windows, align_request(256));
  const auto full = anchor_indices(set.gt_alignment[2]);
  const auto a = b.anchors[0];
  for (int t = 0; t < 200; ++t)
    EXPECT_EQ(a[t].item<std::int64_t>(), std::clamp<std::int64_t>(full[150 + t] - 150, 0, 199));
  EXPECT_EQ(a.narrow(0, 200, 56).abs().sum().item<std::int64_t>(), 0);  // padded rows: 0
}

TEST(Batch, PooledAlignmentColumnsSumToOneOverRealFrames) {
  const TrainingSet& set = small_set();
  const std::vector<int> examples = {1};
  const std::vector<CropWindow> windows = {{0, 300}};
  const Batch b = make_batch(set, examples, windows, enhance_request(320, 8, false));
  const auto sums = b.alignment[0].sum(0);  // per latent music column
  // Tolerance: a latent column sums the 8 frames' weights (each column of total 1, weights
  // rounded once to float32) scaled by 1/8 exactly, ≤ 2 · 8 weights, then torch sums the 40
  // latent rows: 1 + 16 + 40 roundings at 1.
  const double tolerance = test::rounding_bound(1.0, {1, 16, 40});
  for (int j = 0; j < 37; ++j) EXPECT_NEAR(sums[j].item<float>(), 1.0f, tolerance) << "column " << j;
  EXPECT_NEAR(sums[37].item<float>(), 0.5f, tolerance);  // frames 296..299 of 296..303
  EXPECT_EQ(sums.narrow(0, 38, 2).sum().item<float>(), 0.0f);
}

TEST(Batch, WarpedDirectionsAreTheCropsAmateurInMusicTime) {
  const TrainingSet& set = small_set();
  const std::vector<int> examples = {3};
  const std::vector<CropWindow> windows = {{100, 256}};
  BatchRequest request = enhance_request(320, 8, true);
  EXPECT_FALSE(make_batch(set, examples, windows, request).warped_directions.defined());  // only on request
  request.warped_directions = true;
  const Batch b = make_batch(set, examples, windows, request);
  ASSERT_EQ(b.warped_directions.sizes(), (std::vector<std::int64_t>{1, 60, 320}));
  const auto& copy = set.dances.amateurs[3];
  const std::vector<float> expected =
      warp_frames(crop_alignment(set.gt_alignment[3], windows[0]),
                  std::span<const float>(copy.directions).subspan(100 * 60, 256 * 60), 60);
  for (int t : {0, 99, 255})
    for (int c : {0, 29, 59}) EXPECT_EQ(b.warped_directions[0][c][t].item<float>(), expected[t * 60 + c]);
  EXPECT_EQ(b.warped_directions[0].narrow(1, 256, 64).abs().sum().item<float>(), 0.0f);  // padding is zero
}

TEST(Batch, RejectsWindowsThatDoNotFit) {
  const TrainingSet& set = small_set();
  const std::vector<int> examples = {0};
  const std::vector<CropWindow> outside = {{100, 250}};  // copy 0 has 300 frames
  EXPECT_THROW(make_batch(set, examples, outside, align_request(256)), Error);
  const std::vector<CropWindow> too_long = {{0, 300}};
  EXPECT_THROW(make_batch(set, examples, too_long, align_request(256)), Error);
  EXPECT_THROW(make_batch(set, examples, too_long, enhance_request(301, 8, false)), Error);
}

}  // namespace
}  // namespace dancepro::data
