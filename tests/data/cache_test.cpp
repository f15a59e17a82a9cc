#include "dancepro/data/cache.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "dancepro/data/training_set.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/safetensors.hpp"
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

std::vector<std::string> tensor_names(const nn::TensorFile& file) {
  std::vector<std::string> names;
  for (const auto& [name, tensor] : file.tensors) names.push_back(name);
  std::sort(names.begin(), names.end());  // a safetensors file's tensors come in no fixed order
  return names;
}

// The names are the format Python readers see (cache.hpp's layout): each storage writes exactly
// its own tensors.
TEST(Cache, WritesTheTensorsOfItsStorage) {
  const DanceSet set = synthetic::dance_set({300, 200}, 2, 5);
  const auto dir = test::output_dir("cache_tensor_names");
  write_cache(dir / "stored.safetensors", set, options(8, AmateurStorage::Directions));
  write_cache(dir / "recipes.safetensors", set, options(8, AmateurStorage::Recipes));
  const std::vector<std::string> professional_and_songs = {
      "professional.directions", "professional.root_start", "professional.root_steps",
      "professional.bone_lengths", "song.features", "song.range"};
  std::vector<std::string> stored = professional_and_songs, recipes = professional_and_songs;
  stored.insert(stored.end(), {"stored.directions", "stored.root_start", "stored.root_steps", "stored.gt_index"});
  recipes.insert(recipes.end(), {"recipe.keys", "recipe.shifted_keys", "recipe.weights", "recipe.pull"});
  std::sort(stored.begin(), stored.end());
  std::sort(recipes.begin(), recipes.end());
  EXPECT_EQ(tensor_names(nn::read_tensor_file(dir / "stored.safetensors")), stored);
  EXPECT_EQ(tensor_names(nn::read_tensor_file(dir / "recipes.safetensors")), recipes);
}

// Every tensor the writer makes is one the reader needs, and its absence is named.
TEST(Cache, ACacheMissingATensorNamesIt) {
  const DanceSet set = synthetic::dance_set({300, 200}, 2, 6);
  const auto dir = test::output_dir("cache_missing_tensor");
  for (const AmateurStorage storage : {AmateurStorage::Directions, AmateurStorage::Recipes}) {
    write_cache(dir / "whole.safetensors", set, options(8, storage));
    const nn::TensorFile whole = nn::read_tensor_file(dir / "whole.safetensors");
    for (std::size_t dropped = 0; dropped < whole.tensors.size(); ++dropped) {
      nn::TensorFile lacking = whole;
      lacking.tensors.erase(lacking.tensors.begin() + static_cast<std::ptrdiff_t>(dropped));
      const auto path = dir / "lacking.safetensors";
      nn::write_tensor_file(path, lacking);
      const std::string name = whole.tensors[dropped].first;
      try {
        read_cache(path);
        ADD_FAILURE() << "read a cache without '" << name << "'";
      } catch (const Error& e) {
        EXPECT_EQ(e.file(), path.string());
        EXPECT_EQ(e.message(), "training cache lacks tensor '" + name + "'");
      }
    }
  }
}

TEST(Cache, RefusesATensorOfAnotherShapeOrAnUnexpectedOne) {
  const DanceSet set = synthetic::dance_set({300}, 1, 7);
  const auto dir = test::output_dir("cache_odd_tensor");
  write_cache(dir / "whole.safetensors", set, options(8, AmateurStorage::Directions));
  const nn::TensorFile whole = nn::read_tensor_file(dir / "whole.safetensors");

  nn::TensorFile reshaped = whole;
  for (auto& [name, tensor] : reshaped.tensors)
    if (name == "professional.bone_lengths") tensor = tensor.reshape({-1, 10});
  nn::write_tensor_file(dir / "reshaped.safetensors", reshaped);
  try {
    read_cache(dir / "reshaped.safetensors");
    ADD_FAILURE() << "read bone lengths of another shape";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("tensor 'professional.bone_lengths' has dtype Float and shape [2, 10], expected Float [1, 20]"),
              std::string::npos) << e.what();
  }

  nn::TensorFile extra = whole;
  extra.tensors.emplace_back("recipe.keys", torch::zeros({2}, torch::kInt32));
  nn::write_tensor_file(dir / "extra.safetensors", extra);
  try {
    read_cache(dir / "extra.safetensors");
    ADD_FAILURE() << "read a stored-copies cache holding recipe keys";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "training cache holds an unexpected tensor 'recipe.keys'");
  }
}

}  // namespace
}  // namespace dancepro::data
