// The faithfulness check (label `long`): the 20 val dances × 4 copies, made with the
// default config and with the authors' stream and quirks, measured as untouched input with the
// eval library against the authors' own set (DESIGN §6.7: TimeError 23.63 frames, PoseError
// 3.315 root-centred over 20 joints and 3.417 global over 21, FID_k 15.00). Prints the metrics
// and the distributions of weights and shifts beside the paper's description.
//   ctest --test-dir build/<dir> -L long -R Faithfulness --verbose
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "dancepro/augment/augment_dance.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/eval/frechet_distance.hpp"
#include "dancepro/eval/kinetic_features.hpp"
#include "dancepro/eval/pose_error.hpp"
#include "dancepro/eval/time_error.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

struct SetMetrics {
  double time_error = 0, pose_error = 0, pose_error_global = 0, fid_k = 0;
  std::vector<double> weights;  // the used (limb and spine) joints' key weights, interior and ends
  std::vector<double> shifts;   // interior shifts
  int low_keys = 0, keys = 0;
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

SetMetrics measure(const AugmentConfig& config) {
  const auto val = test::shared_dir() / "data/aistpp";
  InputSources sources;
  sources.split = val / "splits/val.txt";
  sources.bvh_dir = val / "bvh";
  const auto dances = list_dances(sources).dances;
  const std::vector<int> canonical(motion::kAistppCanonicalJoints.begin(), motion::kAistppCanonicalJoints.end());
  const std::vector<int> bones(canonical.begin() + 1, canonical.end());
  const RngStream rng = rng_stream_of(config);

  SetMetrics m;
  std::vector<double> te, pe, pe_global;
  Eigen::MatrixXd generated(static_cast<Eigen::Index>(dances.size() * 4), 63), reference(static_cast<Eigen::Index>(dances.size()), 63);
  for (std::size_t d = 0; d < dances.size(); ++d) {
    const auto pro = motion::motion_from_bvh(motion::read_bvh(dances[d].bvh));
    const auto pro_global = motion::global_positions(pro);
    const auto pro_local = motion::root_relative_positions(pro);
    reference.row(static_cast<Eigen::Index>(d)) = eval::kinetic_features(pro_global, pro.joint_count(), canonical);
    const auto analysis = analyse_dance(pro, config);
    for (int k = 1; k <= 4; ++k) {
      auto stream = make_stream(rng, copy_seed(rng, 0, dances[d].name, dances[d].split_index, k));
      const auto amateur = augment_dance(pro, analysis, config, stream, 2);
      const auto global = motion::global_positions(amateur.motion);
      te.push_back(eval::time_error(eval::identity_alignment(pro.frames), amateur.gt_index));
      pe.push_back(eval::pose_error(motion::root_relative_positions(amateur.motion), pro_local,
                                    pro.joint_count(), bones));
      pe_global.push_back(eval::pose_error(global, pro_global, pro.joint_count(), canonical));
      generated.row(static_cast<Eigen::Index>(4 * d + k - 1)) =
          eval::kinetic_features(global, pro.joint_count(), canonical);
      const std::size_t keys = amateur.keys.frames.size();
      for (std::size_t n = 0; n < keys; ++n) {
        ++m.keys;
        m.low_keys += amateur.key_weights[n * 27 + 3] < config.spatial.beta;
        for (int j = 0; j < 27; ++j)
          if (analysis.classes[j] != BoneClass::Fixed) m.weights.push_back(amateur.key_weights[n * 27 + j]);
        if (n > 0 && n + 1 < keys) m.shifts.push_back(amateur.shifts[n]);
      }
    }
  }
  m.time_error = mean(te);
  m.pose_error = mean(pe);
  m.pose_error_global = mean(pe_global);
  m.fid_k = eval::frechet_feature_distance(generated, reference);
  return m;
}

void report(const char* label, const SetMetrics& m) {
  std::printf("\n%s: TimeError %.3f frames | PoseError %.4f (root-centred, 20 joints) | %.4f (global, 21) | FID_k %.2f\n",
              label, m.time_error, m.pose_error, m.pose_error_global, m.fid_k);
  std::vector<int> wbins(11, 0), sbins(10, 0);
  for (double w : m.weights) ++wbins[std::clamp(static_cast<int>((w - 0.2) / 0.2), 0, 10)];
  std::vector<double> abs_shifts;
  for (double s : m.shifts) {
    ++sbins[std::clamp(static_cast<int>((s + 50) / 10), 0, 9)];
    abs_shifts.push_back(std::abs(s));
  }
  std::sort(abs_shifts.begin(), abs_shifts.end());
  const auto [wmin, wmax] = std::minmax_element(m.weights.begin(), m.weights.end());
  const auto [smin, smax] = std::minmax_element(m.shifts.begin(), m.shifts.end());
  std::printf("  weights: %zu (%d keys, %d low / %d high), range [%.3f, %.3f], 0.2-wide bins from 0.2:",
              m.weights.size(), m.keys, m.low_keys, m.keys - m.low_keys, *wmin, *wmax);
  for (int b : wbins) std::printf(" %d", b);
  std::printf("\n  shifts: %zu, range [%.2f, %.2f], mean |s| %.1f, median |s| %.1f, |s| > 40: %.0f%%, 10-frame bins from -50:",
              m.shifts.size(), *smin, *smax, mean(abs_shifts), abs_shifts[abs_shifts.size() / 2],
              100.0 * static_cast<double>(std::count_if(abs_shifts.begin(), abs_shifts.end(), [](double s) { return s > 40; })) /
                  static_cast<double>(abs_shifts.size()));
  for (int b : sbins) std::printf(" %d", b);
  std::printf("\n");
}

// DESIGN §6.7, the authors' 80 amateurs measured as shipped.
constexpr double kTimeError = 23.63, kPoseError = 3.315, kPoseErrorGlobal = 3.417;

TEST(Faithfulness, DefaultConfigLandsWithinFifteenPercentOfTheAuthorsSet) {
  const auto m = measure(AugmentConfig{});
  report("dancepro defaults (slerp, crossings redrawn, hashed seeds, seed 0)", m);
  RecordProperty("time_error", std::to_string(m.time_error));
  RecordProperty("pose_error", std::to_string(m.pose_error));
  RecordProperty("pose_error_global", std::to_string(m.pose_error_global));
  RecordProperty("fid_k", std::to_string(m.fid_k));
  // Not rounding bounds: another random stream gives another sample of copies, whose means over
  // 80 copies spread by about 1/√80 of the per-copy spread (~0.5 of the mean): ±5.6%; 15% is
  // close to 3 of those.
  EXPECT_NEAR(m.time_error, kTimeError, 0.15 * kTimeError);
  EXPECT_NEAR(m.pose_error, kPoseError, 0.15 * kPoseError);
  EXPECT_NEAR(m.pose_error_global, kPoseErrorGlobal, 0.15 * kPoseErrorGlobal);
  const auto [wmin, wmax] = std::minmax_element(m.weights.begin(), m.weights.end());
  EXPECT_GT(*wmin, 0.2);
  EXPECT_LT(*wmax, 2.4);
}

TEST(Faithfulness, AuthorsStreamAndQuirksRemakeTheAuthorsSet) {
  AugmentConfig config;
  config.quirks = "authors";
  config.rng = "numpy";
  const auto m = measure(config);
  report("quirks: authors, rng: numpy, seed 0 (the authors' seeds)", m);
  RecordProperty("fid_k", std::to_string(m.fid_k));
  // The authors' seeds remake their copies: DESIGN's printed values, ± half the last digit
  // (twice that for TimeError, whose last copy's floored gt value moves it by < 0.005).
  EXPECT_NEAR(m.time_error, kTimeError, 0.01);
  EXPECT_NEAR(m.pose_error, kPoseError, 0.005);
  EXPECT_NEAR(m.pose_error_global, kPoseErrorGlobal, 0.005);
}

}  // namespace
}  // namespace dancepro::augment
