// The untouched-input metrics on ../shared/data/amateur_val against the reference values its
// metrics.json gives (DESIGN §6.7), for every option that has a reference.
#include "dancepro/eval/set_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>


#include "support/amateur_val.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

// Agreement with the reference, which ran the authors' loader and FK (numpy, float64) on the same
// files. Our side is our compiled float64 code, the same bits on every x86-64 CPU (but for
// glibc's sin/cos, within an ulp), so these bound a fixed difference between two algorithms,
// not a CPU's rounding. TimeError needs no FK: |j − gt[j]| summed over ≤ 2,878 frames, positive
// terms, so exact to γ_2878 ≈ 3.2e-13 relative in either order. PoseError differs by the FK's
// operation order and the authors' degree-to-radian and Euler-matrix formulas (between 1e−10 and
// 1e−9 relative on these files).
constexpr double kTimeErrorRelative = 1e-12;
constexpr double kPoseErrorRelative = 1e-9;
// scipy's sqrtm of the singular product Σ_g Σ_r (rank ≤ 19 of 63) keeps round-off in its null
// eigenvalues, whose square roots lower the reference FID by ~1e−5 (1–2e−6 relative); ours drops
// them (frechet_distance.cpp).
constexpr double kFidRelative = 5e-6;

const nlohmann::json& reference() { return test::amateur_val_reference(); }

// The 80 dances, read once for all tests.
const PositionSet& amateur_val() {
  static const PositionSet set = load_position_set(
      read_amateur_manifest(test::amateur_val_folder() / "manifest.json", test::amateur_val_bvh_dir()));
  return set;
}

// The dances of copy k (names ending in _k) against the same 20 professionals.
PositionSet copy_k(int k) {
  PositionSet set = amateur_val();
  std::erase_if(set.amateurs, [k](const AmateurDanceData& d) { return !d.positions.name.ends_with("_" + std::to_string(k)); });
  return set;
}

EvalOptions without_fid_g() {
  EvalOptions options;
  options.geometric = false;
  return options;
}

void expect_relative(double value, double expected, double relative, const std::string& what) {
  EXPECT_NEAR(value, expected, relative * std::abs(expected)) << what;
}

TEST(UntouchedInput, DefaultsReproduceTheAmateurValReference) {
  const SetMetrics m = evaluate_set(amateur_val(), without_fid_g());
  ASSERT_EQ(m.dances.size(), 80u);
  EXPECT_EQ(m.reference_count, 20u);
  EXPECT_EQ(m.joint_map, "aistpp");
  const auto& items = reference()["items"];
  for (std::size_t i = 0; i < m.dances.size(); ++i) {
    ASSERT_EQ(m.dances[i].name, items[i]["name"]);
    expect_relative(m.dances[i].time_error, items[i]["time_error"], kTimeErrorRelative, m.dances[i].name);
    // Root-centred, 20 joints: the reference's root-relative 21-joint mean, whose root term is 0.
    expect_relative(m.dances[i].pose_error, items[i]["pose_error_rootrel_21"].get<double>() * 21 / 20, kPoseErrorRelative,
                    m.dances[i].name);
  }
  const auto& overall = reference()["overall"];
  expect_relative(m.time_error, overall["time_error"]["mean"], kTimeErrorRelative, "TimeError");
  expect_relative(m.pose_error, overall["pose_error_rootrel_21"]["mean"].get<double>() * 21 / 20, kPoseErrorRelative,
                  "PoseError");
  // DESIGN §6.7 as printed: half the last printed digit.
  EXPECT_NEAR(m.time_error, 23.63, 0.005);
  EXPECT_NEAR(m.pose_error, 3.315, 0.0005);
  expect_relative(m.fid_k, reference()["fid_k"]["amateur80_vs_proval20"]["21joints"]["gt_norm"], kFidRelative, "FID_k");
  EXPECT_TRUE(m.fid_k_unscalable.empty());
}

TEST(UntouchedInput, RootCentredWithTheRootIsTheReferenceRootRelativeValue) {
  EvalOptions options = without_fid_g();
  options.pose_include_root = true;
  const SetMetrics m = evaluate_set(amateur_val(), options);
  const auto& spread = reference()["overall"]["pose_error_rootrel_21"];
  expect_relative(m.pose_error, spread["mean"], kPoseErrorRelative, "mean");
  expect_relative(m.pose_error_spread.min, spread["min"], kPoseErrorRelative, "min");
  expect_relative(m.pose_error_spread.median, spread["median"], kPoseErrorRelative, "median");
  expect_relative(m.pose_error_spread.max, spread["max"], kPoseErrorRelative, "max");
}

TEST(UntouchedInput, GlobalPoseErrorIsTheReferenceValuePerDanceAndPooled) {
  EvalOptions options = without_fid_g();
  options.pose_space = PoseSpace::Global;
  options.pose_include_root = true;
  const SetMetrics m = evaluate_set(amateur_val(), options);
  const auto& items = reference()["items"];
  for (std::size_t i = 0; i < m.dances.size(); ++i)
    expect_relative(m.dances[i].pose_error, items[i]["pose_error"], kPoseErrorRelative, m.dances[i].name);
  expect_relative(m.pose_error, reference()["overall"]["pose_error"]["mean"], kPoseErrorRelative, "PoseError");
  EXPECT_NEAR(m.pose_error, 3.417, 0.0005);  // as printed: half the last digit

  options.pooling = Pooling::Frames;
  const SetMetrics pooled = evaluate_set(amateur_val(), options);
  expect_relative(pooled.pose_error, reference()["overall"]["pose_error_framepooled"], kPoseErrorRelative,
                  "pooled PoseError");
  expect_relative(pooled.time_error, reference()["overall"]["time_error_framepooled"], kTimeErrorRelative,
                  "pooled TimeError");
}

TEST(UntouchedInput, UnionNormalisedFidKIsTheReferenceValue) {
  EvalOptions options = without_fid_g();
  options.fid_normalisation = FeatureNormalisation::Union;
  const SetMetrics m = evaluate_set(amateur_val(), options);
  expect_relative(m.fid_k, reference()["fid_k"]["amateur80_vs_proval20"]["21joints"]["union_norm"], kFidRelative,
                  "FID_k");
  EXPECT_NEAR(m.fid_k, 7.56, 0.005);  // as printed: half the last digit
}

TEST(UntouchedInput, FidKOfEachCopyAgainstTheTwentyProfessionalsIsTheReference) {
  // 20 amateur vs 20 professional dances in 63 dimensions: both covariances have rank ≤ 19, the
  // hardest case for the matrix square root.
  for (int k = 1; k <= 4; ++k) {
    const auto& expected = reference()["fid_k"]["per_copy_k_amateur20_vs_proval20"][std::to_string(k)]["21joints"];
    EvalOptions options = without_fid_g();
    expect_relative(evaluate_set(copy_k(k), options).fid_k, expected["gt_norm"], kFidRelative,
                    "copy " + std::to_string(k));
    options.fid_normalisation = FeatureNormalisation::Union;
    expect_relative(evaluate_set(copy_k(k), options).fid_k, expected["union_norm"], kFidRelative,
                    "copy " + std::to_string(k));
  }
}

TEST(UntouchedInput, FidGFlagsRelationsThatNoProfessionalShows) {
  // Four relations (lying down, both hands near the floor, feature 28's plane) never hold in the
  // 20 professional dances but do in some amateur frames: with reference normalisation they
  // make FID_g meaningless, and the metrics say so; union normalisation is well defined.
  const SetMetrics m = evaluate_set(amateur_val());
  EXPECT_EQ(m.fid_g_unscalable, (std::vector<int>{27, 28, 29, 30}));
  EXPECT_GT(m.fid_g, 1e10);
  // Tolerance: both constants are printed to 5 and 6 significant digits (±0.5e-5, ±0.5e-4):
  // their quotient 0.0592 is known to ±(0.5e-5/13.73 + 0.0592 · 0.5e-4/13.73) ≈ 6e-7; 1e-5 is
  // the leg length's own rounding (the scale is computed from the file's bones).
  EXPECT_NEAR(m.smpl_metres_per_unit, 0.81291 / 13.7347, 1e-5);
  EvalOptions options;
  options.fid_normalisation = FeatureNormalisation::Union;
  const SetMetrics u = evaluate_set(amateur_val(), options);
  EXPECT_TRUE(u.fid_g_unscalable.empty());
  EXPECT_GT(u.fid_g, 0.0);
  EXPECT_LT(u.fid_g, 100.0);
}

TEST(UntouchedInput, ProfessionalsAlignBetterWithTheBeatsThanTheirAmateurCopies) {
  if (!audio::have_decoder()) GTEST_SKIP() << "built without an audio decoder";
  // The amateurs are the professionals time-warped by up to ±50 frames between key points
  // (DESIGN §5.3), so their speed minima drift off the music's beats. The professional value is
  // the AIST++ ground-truth scale of the literature (Bailando reports 0.24 on SMPL joints).
  const AmateurManifest manifest = read_amateur_manifest(test::amateur_val_folder() / "manifest.json", test::amateur_val_bvh_dir());
  PositionSetOptions set_options;
  set_options.music_beats = true;
  const PositionSet set = load_position_set(manifest, set_options);
  for (const auto variant : {BeatAlignVariant::Bailando, BeatAlignVariant::Aist}) {
    EvalOptions options = without_fid_g();
    options.beat_align = variant;
    const SetMetrics m = evaluate_set(set, options);
    EXPECT_GT(m.professional_beat_align, m.beat_align + 0.03);
    EXPECT_GT(m.beat_align, 0.1);
    EXPECT_LT(m.professional_beat_align, 0.3);
    for (const DanceMetrics& d : m.dances) {
      EXPECT_GE(d.beat_align, 0.0);
      EXPECT_LE(d.beat_align, 1.0);
    }
  }
  PositionSet without_beats = set;
  without_beats.has_music_beats = false;
  EXPECT_TRUE(std::isnan(evaluate_set(without_beats, without_fid_g()).beat_align));
}

TEST(UntouchedInput, LeavesFidUndefinedWithFewerThanTwoDancesOnASide) {
  PositionSet set = amateur_val();
  set.amateurs.resize(1);
  const SetMetrics metrics = evaluate_set(set, without_fid_g());
  EXPECT_TRUE(std::isnan(metrics.fid_k));
  EXPECT_EQ(metrics.dances.size(), 1u);
  EXPECT_DOUBLE_EQ(metrics.time_error, metrics.dances.front().time_error);
  EXPECT_GT(metrics.pose_error, 0);
}

TEST(UntouchedInput, RejectsASetWithoutAmateurDances) {
  PositionSet set = amateur_val();
  set.amateurs.clear();
  EXPECT_THROW(evaluate_set(set, without_fid_g()), Error);
}

}  // namespace
}  // namespace dancepro::eval
