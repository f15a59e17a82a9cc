#include "dancepro/data/cache.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "dancepro/data/training_set.hpp"
#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"
#include "amateur_val_set.hpp"
#include "synthetic_dances.hpp"

namespace dancepro::data {
namespace {

CacheOptions options(int bits, AmateurStorage storage) {
  CacheOptions o;
  o.direction_bits = bits;
  o.amateurs = storage;
  return o;
}

double max_angle_degrees(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (std::size_t v = 0; v + 2 < a.size(); v += 3) {
    const Eigen::Vector3d x(a[v], a[v + 1], a[v + 2]), y(b[v], b[v + 1], b[v + 2]);
    worst = std::max(worst, std::atan2(x.cross(y).norm(), x.dot(y)) * 180.0 / M_PI);
  }
  return worst;
}

// Tolerance for a root track stored as float16 steps with error feedback (cache.cpp): every
// position is within half a float16 rounding of the largest step (relative 2^-11), plus the
// float32 rounding of the reconstruction and of the test's difference at the positions' size.
double root_tolerance(const std::vector<float>& root) {
  double step = 0, size = 0;
  for (std::size_t i = 0; i < root.size(); ++i) {
    size = std::max(size, static_cast<double>(std::abs(root[i])));
    if (i >= 3) step = std::max(step, static_cast<double>(std::abs(root[i] - root[i - 3])));
  }
  return step * 0x1p-11 + test::rounding_bound(size, {3});
}

// The largest angle of an 8-bit octahedral code, with margin for float32 rounding (~1e-5°):
// a property of the encoding and of these directions, not of a CPU (octahedral_test.cpp).
constexpr double kEightBitAngleDegrees = 0.65;

float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(Cache, StoredCopiesComeBackWithinTheQuantisation) {
  const DanceSet set = synthetic::dance_set({420, 700}, 2, 1);
  const auto path = test::output_dir("cache_stored") / "set.safetensors";
  write_cache(path, set, options(8, AmateurStorage::Directions));
  const DanceSet back = read_cache(path);
  ASSERT_EQ(back.professionals.size(), 2u);
  ASSERT_EQ(back.amateurs.size(), 4u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto &p = set.professionals[i], &q = back.professionals[i];
    EXPECT_EQ(q.name, p.name);
    EXPECT_EQ(q.song, p.song);
    EXPECT_EQ(q.frames, p.frames);
    EXPECT_EQ(q.bone_lengths, p.bone_lengths);
    EXPECT_LT(max_angle_degrees(q.directions, p.directions), kEightBitAngleDegrees);
    EXPECT_LT(max_difference(q.root_positions, p.root_positions), root_tolerance(p.root_positions));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto &a = set.amateurs[i], &b = back.amateurs[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.professional, a.professional);
    EXPECT_EQ(b.copy, a.copy);
    EXPECT_EQ(b.gt_index, a.gt_index);  // float64, exact
    EXPECT_FALSE(b.recipe.has_value());
    EXPECT_LT(max_angle_degrees(b.directions, a.directions), kEightBitAngleDegrees);
    EXPECT_LT(max_difference(b.root_positions, a.root_positions), root_tolerance(a.root_positions));
  }
}

TEST(Cache, RootStepsDoNotDriftAlongALongDance) {
  DanceSet set = synthetic::dance_set({2878}, 0, 2);
  auto& root = set.professionals[0].root_positions;
  for (std::size_t t = 0; t < root.size() / 3; ++t) root[3 * t] = 80.0f + 0.011f * t;  // far out, slow
  const auto path = test::output_dir("cache_drift") / "set.safetensors";
  write_cache(path, set);
  const auto back = read_cache(path).professionals[0].root_positions;
  // float16 steps of ~0.011 round by ≤ 4e-6; with error feedback that is also the final error
  // (root_tolerance: that, plus float32 rounding at 80 + 0.011 · 2877 ≈ 112). Without the
  // feedback the 2,877 roundings would add up to ~1e-2.
  EXPECT_LT(std::abs(back[3 * 2877] - root[3 * 2877]), root_tolerance(root));
}

TEST(Cache, RecipeCopiesAreMadeAgainOnLoad) {
  const DanceSet set = synthetic::dance_set({500}, 3, 3);
  const auto path = test::output_dir("cache_recipes") / "set.safetensors";
  write_cache(path, set, options(16, AmateurStorage::Recipes));
  DanceSet back = read_cache(path);
  EXPECT_TRUE(back.amateurs[0].directions.empty());
  make_missing_amateurs(back);
  ASSERT_EQ(back.amateurs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto &a = set.amateurs[i], &b = back.amateurs[i];
    ASSERT_TRUE(b.recipe.has_value());
    EXPECT_EQ(b.recipe->keys, a.recipe->keys);
    EXPECT_EQ(b.recipe->shifted_keys, a.recipe->shifted_keys);
    EXPECT_EQ(b.recipe->weights, a.recipe->weights);
    EXPECT_EQ(b.recipe->pull, a.recipe->pull);
    EXPECT_EQ(b.gt_index, a.gt_index);
    // Made from the 16-bit professional: as close as that. A 16-bit code is within 3h/√2 =
    // 0.0037° (octahedral_test.cpp); the blend v = S·d + (1 − S)·u turns an angle error by
    // S / |v|, which for the synthetic weights S ∈ [0.3, 2.3] and unit d, u is at most 2.3
    // (|v| ≥ |2S − 1|, and ≥ 0.4 at S = 0.3): 0.0085° < 0.01°.
    EXPECT_LT(max_angle_degrees(b.directions, a.directions), 0.01);
  }
}

TEST(Cache, SongFeaturesKeepTheirRangeToAQuantisationStep) {
  const DanceSet set = synthetic::dance_set({300}, 0, 4);
  const auto path = test::output_dir("cache_songs") / "set.safetensors";
  write_cache(path, set);
  const auto& a = set.songs[0];
  const DanceSet back = read_cache(path);
  const auto& b = back.songs[0];
  EXPECT_EQ(b.song, a.song);
  ASSERT_EQ(b.values.size(), a.values.size());
  const auto [lo, hi] = std::minmax_element(a.values.begin(), a.values.end());
  // Tolerance: uint8 codes over [lo, hi] round to half of (hi − lo) / 255, plus the float32
  // rounding of the code's scale and offset (3 roundings at max(|lo|, |hi|)).
  EXPECT_LE(max_difference(a.values, b.values),
            (*hi - *lo) / 510.0 + test::rounding_bound(std::max(std::abs(*lo), std::abs(*hi)), {3}));
}

TEST(Cache, SummaryCountsWhatIsInside) {
  const DanceSet set = synthetic::dance_set({300, 400}, 2, 5);
  const auto path = test::output_dir("cache_summary") / "set.safetensors";
  CacheOptions described = options(8, AmateurStorage::Recipes);
  described.description = "two made-up dances";
  write_cache(path, set, described);
  const CacheSummary s = summarise_cache(path);
  EXPECT_EQ(s.description, "two made-up dances");
  EXPECT_EQ(s.direction_bits, 8);
  EXPECT_EQ(s.professionals, 2);
  EXPECT_EQ(s.amateurs, 4);
  EXPECT_EQ(s.professional_frames, 700);
  EXPECT_EQ(s.amateur_frames, 1400);
}

TEST(Cache, RefusesToStoreWhatACopyLacks) {
  DanceSet set = synthetic::dance_set({300}, 1, 6);
  set.amateurs[0].recipe.reset();
  const auto path = test::output_dir("cache_refuse") / "set.safetensors";
  EXPECT_THROW(write_cache(path, set, options(8, AmateurStorage::Recipes)), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  set.amateurs[0].directions.clear();
  EXPECT_THROW(write_cache(path, set, options(8, AmateurStorage::Directions)), Error);
}

// DESIGN §3.2's choice of 8-bit directions for the train split, measured on the real val dances:
// what quantisation alone costs in PoseError (against 3.315 for the untouched input).
TEST(Cache, EightBitDirectionsCostAThirtiethOfAUnitOfPoseError) {
  const DanceSet& set = testing_data::amateur_val_set();
  const auto path = test::output_dir("cache_val") / "val.safetensors";
  for (const int bits : {8, 16}) {
    write_cache(path, set, options(bits, AmateurStorage::Directions));
    const DanceSet back = read_cache(path);
    double error = 0;
    for (std::size_t i = 0; i < set.professionals.size(); ++i)
      error += testing_data::pose_error_between(back.professionals[i].directions, set.professionals[i].directions,
                                                set.professionals[i]) / static_cast<double>(set.professionals.size());
    // Modelling bounds (DESIGN §3.2), not rounding ones: what the quantisation costs on these
    // 20 dances, 0.030 and 0.0001 skeleton units; float32 FK moves them by ~1e-6 of PoseError
    // (3.315), so the margins hold on any CPU.
    if (bits == 8) EXPECT_LT(error, 0.035);
    else EXPECT_LT(error, 0.0005);
  }
}

TEST(Cache, RejectsAFileThatIsNotACache) {
  const auto path = test::output_dir("cache_foreign") / "other.safetensors";
  std::ofstream(path) << "not a safetensors file at all";
  EXPECT_THROW(read_cache(path), Error);
}

}  // namespace
}  // namespace dancepro::data
