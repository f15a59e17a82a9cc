#include "dancepro/train/validation.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "../data/amateur_val_set.hpp"
#include "dancepro/data/cache.hpp"
#include "dancepro/train/alignment_paths.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

// The val cache as training reads it (16-bit directions) reproduces DESIGN §6.7's reference
// metrics of the untouched input: TimeError 23.63 frames, PoseError 3.315.
TEST(Validation, UntouchedInputMatchesTheReferenceMetrics) {
  const auto path = test::output_dir("validation_val") / "val.safetensors";
  data::CacheOptions options;
  options.direction_bits = 16;
  data::write_cache(path, data::testing_data::amateur_val_set(), options);
  const data::TrainingSet val = data::prepare_training_set(data::read_cache(path), 2);
  // DESIGN §6.7 gives these to 2 and 3 decimals: half a unit of the last digit is the reference's
  // own rounding. TimeError is exact double arithmetic on the stored gt_index (the identity path
  // needs no directions), so 0.005 is all of it. PoseError reads directions through the 16-bit
  // octahedral codes: a code step of 2/65,535 turns a bone by ≤ 4.3e-5 rad, by ≈ 1e-5 rad RMS
  // (a uniform rounding error), in independent directions from bone to bone, so a joint moves by
  // ≈ 1e-5 · √Σℓ² along its chain from the root (≤ 10.2 units: the leg, ℓ = 2.3, 6.4, 7.3, 2.0)
  // ≈ 1e-4 units on average, and the mean PoseError by no more (docs/training.md §2 measured
  // 0.0001): 0.0005 + 0.0001 < 0.001.
  EXPECT_NEAR(input_time_error(val), 23.63, 0.005);
  EXPECT_NEAR(input_pose_error(val), 3.315, 0.001);
}

TEST(Validation, IdentityPathsGiveTheInputsTimeError) {
  const data::TrainingSet val = data::prepare_training_set(data::testing_data::amateur_val_set(), 2);
  std::vector<align::Path> identity;
  for (int e = 0; e < val.size(); ++e) {
    align::Path p;
    for (int t = 0; t < val.frames(e); ++t) p.push_back({t, t});
    identity.push_back(p);
  }
  // Both sides compute the same double sums of the same integers and gt values.
  EXPECT_DOUBLE_EQ(mean_time_error(identity, val), input_time_error(val));
}

}  // namespace
}  // namespace dancepro::train
