#include "dancepro/data/augment_output.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "amateur_val_set.hpp"
#include "dancepro/data/amateur_resynthesis.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"

namespace dancepro::data {
namespace {

using testing_data::amateur_val_set;
using testing_data::pose_error_between;

TEST(AugmentOutput, ReadsEveryCopyWithItsProfessionalAndSong) {
  const DanceSet& set = amateur_val_set();
  std::ifstream in(test::shared_dir() / "data/amateur_val/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  ASSERT_EQ(set.amateurs.size(), 80u);
  EXPECT_EQ(set.professionals.size(), 20u);
  EXPECT_EQ(set.songs.size(), 10u);
  for (std::size_t i = 0; i < 80; ++i) {
    const auto& item = manifest["items"][i];
    const AmateurCopy& a = set.amateurs[i];
    const ProfessionalDance& p = set.professionals[a.professional];
    EXPECT_EQ(a.name, item["name"]);
    EXPECT_EQ(a.copy, item["k"]);
    EXPECT_EQ(p.name, item["professional"]);
    EXPECT_EQ(p.song, item["song"]);
    EXPECT_EQ(p.frames, item["frames"]);
    EXPECT_EQ(a.directions.size(), static_cast<std::size_t>(p.frames) * 60);
    EXPECT_EQ(a.gt_index, io::read_npy(test::shared_dir() / "data/amateur_val" / item["gt_index"].get<std::string>()).to<double>());
    ASSERT_TRUE(a.recipe.has_value());
    EXPECT_EQ(a.recipe->keys, item["keypoints"].get<std::vector<int>>());
  }
  for (const auto& s : set.songs) EXPECT_GT(s.frames, 0) << s.song;
}

TEST(AugmentOutput, ProfessionalDirectionsAreUnitAndLengthsAreTheSkeletons) {
  const ProfessionalDance& p = amateur_val_set().professionals[0];
  // Tolerance: a direction normalised and rounded to float32 (≤ 3 roundings of a unit vector's
  // components), then the test's 3-term norm: 6 roundings at 1.
  for (std::size_t v = 0; v < p.directions.size(); v += 3)
    ASSERT_NEAR(std::hypot(p.directions[v], p.directions[v + 1], p.directions[v + 2]), 1.0f,
                test::rounding_bound(1.0, {6}));
  // Tolerances: the table gives 4 decimals (±0.5e-4), and a length is a 3-term norm of the
  // file's offsets rounded to float32 (4 roundings); the hand's offset 0.75 is exact in binary.
  EXPECT_NEAR(p.bone_lengths[2], 7.3389f, 0.5e-4 + test::rounding_bound(7.3389, {4}));  // shin, DESIGN §5.1 table
  EXPECT_NEAR(p.bone_lengths[15], 0.75f, test::rounding_bound(0.75, {4}));              // left hand
}

// The untouched input's PoseError from the directions read here is DESIGN §6.7's reference
// value (3.315, measured with the authors' loader and FK).
TEST(AugmentOutput, UntouchedInputHasTheReferencePoseError) {
  const DanceSet& set = amateur_val_set();
  double sum = 0;
  for (const auto& a : set.amateurs)
    sum += pose_error_between(a.directions, set.professionals[a.professional].directions, set.professionals[a.professional]);
  // Tolerance: the reference is printed to 3 decimals (±0.0005); float32 FK moves the mean by
  // about 1e-6 of it, far inside that.
  EXPECT_NEAR(sum / 80.0, 3.315, 0.0005);
}

// The cache's premise (amateur_recipe.hpp): copies made again from their recipe, without the
// augmentation's IK, stay close to the authors' generator output.
TEST(AugmentOutput, CopiesRemadeFromTheirRecipesStayCloseToTheAuthors) {
  const DanceSet& set = amateur_val_set();
  double remade = 0, untouched = 0;
  for (const auto& a : set.amateurs) {
    const ProfessionalDance& p = set.professionals[a.professional];
    AmateurCopy again;
    resynthesise_amateur(p, *a.recipe, again);
    remade += pose_error_between(again.directions, a.directions, p) / 80.0;
    untouched += pose_error_between(a.directions, p.directions, p) / 80.0;
    // The same ground truth, up to the manifest's 6-decimal shifts — and the authors' floor of the
    // last value, which moves it by one frame in three items.
    const std::size_t last = a.gt_index.size() - 1;
    // Tolerance: each shifted key is k + a shift rounded to 6 decimals (±0.5e-6); the ground
    // truth at x between two knots moves by at most the inverse slope of that segment per knot
    // moved, so by 2 · 0.5e-6 · the largest inverse slope, plus float64 rounding at the frame
    // numbers.
    double steepest = 0;
    for (std::size_t n = 0; n + 1 < a.recipe->keys.size(); ++n)
      steepest = std::max(steepest, (a.recipe->keys[n + 1] - a.recipe->keys[n]) /
                                        (a.recipe->shifted_keys[n + 1] - a.recipe->shifted_keys[n]));
    const double tolerance = 2 * 0.5e-6 * steepest + test::rounding_bound(static_cast<double>(last), {16}, test::kFloat64Roundoff);
    for (std::size_t j = 0; j < last; ++j) ASSERT_NEAR(again.gt_index[j], a.gt_index[j], tolerance) << a.name << " frame " << j;
    EXPECT_LE(std::abs(again.gt_index[last] - a.gt_index[last]), 1.0) << a.name;
  }
  // Modelling bounds, not rounding ones: a copy made again differs from the authors' by the IK
  // the recipe leaves out (0.045 skeleton units here); float32 rounding moves these sums by
  // about 1e-6 of them, so they hold on any CPU.
  EXPECT_LT(remade, 0.05);
  EXPECT_LT(remade, 0.02 * untouched);
}

TEST(AugmentOutput, RejectsAManifestOfAnotherSchema) {
  const auto dir = test::output_dir("augment_output_foreign");
  std::ofstream(dir / "manifest.json") << R"({"schema": "something_else", "version": 1, "items": []})";
  AugmentOutputSource source;
  source.manifest = dir / "manifest.json";
  EXPECT_THROW(read_augment_output(source, audio::exact_preset()), Error);
}

// eval refused a manifest without items and the training sets read it as an empty set; both
// take the rules of augment's reader now.
TEST(AugmentOutput, RejectsAManifestWithoutItems) {
  const auto dir = test::output_dir("augment_output_empty");
  std::ofstream(dir / "manifest.json")
      << R"({"schema": "amateur_val", "version": 1, "weighted_joints": {"limb": [], "spine": []}, "items": []})";
  AugmentOutputSource source;
  source.manifest = dir / "manifest.json";
  try {
    read_augment_output(source, audio::exact_preset());
    FAIL() << "read a manifest without items";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), source.manifest.string());
    EXPECT_EQ(e.message(), "'items' must be a non-empty list");
  }
}

}  // namespace
}  // namespace dancepro::data
