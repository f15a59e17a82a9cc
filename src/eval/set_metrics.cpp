#include "dancepro/eval/set_metrics.hpp"

#include <cmath>

#include "dancepro/eval/geometric_features.hpp"
#include "dancepro/eval/pose_error.hpp"
#include "dancepro/eval/time_error.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

// The feature rows FID_k and FID_g take from one dance.
struct DanceFeatures {
  Eigen::VectorXd kinetic;
  Eigen::VectorXd geometric;
  double metres_per_unit = 0;
};

DanceFeatures features_of(const DancePositions& dance, const EvalOptions& options) {
  DanceFeatures f;
  KineticFeatureOptions kinetic = options.kinetic;
  kinetic.frame_time = 1.0 / dance.fps;
  // DESIGN §6.4: global positions (root trajectory included) of the canonical joints.
  f.kinetic = kinetic_features(dance.global, dance.skeleton.joint_count(), dance.canonical, kinetic);
  if (options.geometric) {
    f.metres_per_unit = smpl_scale_by_leg_length(motion::canonical_bone_lengths(dance.skeleton, dance.canonical));
    f.geometric = geometric_features(dance.global, dance.skeleton.joint_count(),
                                     resolve_smpl_joints(options.smpl_roles, dance.canonical), f.metres_per_unit);
  }
  return f;
}

Eigen::MatrixXd stack(const std::vector<DanceFeatures>& features, Eigen::VectorXd DanceFeatures::*row) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(features.size()), (features.front().*row).size());
  for (std::size_t i = 0; i < features.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = (features[i].*row).transpose();
  return m;
}

double dance_pose_error(const DancePositions& amateur, const DancePositions& professional,
                        const EvalOptions& options) {
  // DESIGN §6.3: the 20 non-root canonical joints by default, all 21 with `--joints 21`.
  const std::span<const int> joints = options.pose_include_root ? std::span<const int>(amateur.canonical)
                                                                : std::span<const int>(amateur.canonical).subspan(1);
  const int joint_count = amateur.skeleton.joint_count();
  if (options.pose_space == PoseSpace::Global)
    return pose_error(amateur.global, professional.global, joint_count, joints);
  return pose_error(root_centred(amateur), root_centred(professional), joint_count, joints);
}

double dance_beat_align(const DancePositions& dance, std::span<const int> music_beats, BeatAlignVariant variant) {
  const std::vector<int> beats = motion_beats(dance.global, dance.skeleton.joint_count(), dance.canonical, variant);
  return beat_align_score(music_beats, beats, static_cast<int>(dance.frames), variant);
}

// Runs one dance's part of the evaluation; an error about its contents (too short, a value that
// overflows) names its file.
template <class F>
auto for_dance(const DancePositions& dance, F&& compute) {
  try {
    return compute();
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(dance.bvh.string(), e.message());
  }
}

// Features that overflowed (a BVH value of 1e308) are refused at their dance, before the
// Fréchet distance would report them without saying whose they are.
DanceFeatures checked_features_of(const DancePositions& dance, const EvalOptions& options) {
  return for_dance(dance, [&] {
    DanceFeatures f = features_of(dance, options);
    if (!f.kinetic.allFinite()) throw Error("kinetic features are not finite (the dance's values are too large)");
    if (options.geometric && !f.geometric.allFinite())
      throw Error("geometric features are not finite (the dance's values are too large)");
    return f;
  });
}

}  // namespace

SetMetrics evaluate_set(const PositionSet& set, const EvalOptions& options) {
  if (set.amateurs.empty()) throw Error("evaluation: no dances to evaluate");
  SetMetrics result;
  std::vector<std::int64_t> frames;
  std::vector<double> time_errors;
  std::vector<double> pose_errors;
  std::vector<double> beat_aligns;
  std::vector<double> professional_beat_aligns;
  std::vector<DanceFeatures> amateur_features;
  for (const AmateurDanceData& amateur : set.amateurs) {
    const DancePositions& dance = amateur.positions;
    DanceMetrics metrics;
    metrics.name = dance.name;
    metrics.frames = dance.frames;
    metrics.time_error = for_dance(dance, [&] {
      return time_error(amateur.alignment.empty() ? identity_alignment(dance.frames) : amateur.alignment,
                        amateur.gt_index);
    });
    const DancePositions& professional = set.professionals.at(amateur.professional);
    metrics.pose_error = for_dance(dance, [&] { return dance_pose_error(dance, professional, options); });
    if (!std::isfinite(metrics.pose_error))
      throw Error(dance.bvh.string(), "PoseError is not finite (the dance's values are too large)");
    if (set.has_music_beats) {
      metrics.beat_align = for_dance(dance, [&] { return dance_beat_align(dance, amateur.music_beats, options.beat_align); });
      metrics.professional_beat_align =
          for_dance(professional, [&] { return dance_beat_align(professional, amateur.music_beats, options.beat_align); });
      beat_aligns.push_back(metrics.beat_align);
      professional_beat_aligns.push_back(metrics.professional_beat_align);
    }
    frames.push_back(metrics.frames);
    time_errors.push_back(metrics.time_error);
    pose_errors.push_back(metrics.pose_error);
    result.dances.push_back(std::move(metrics));
    amateur_features.push_back(checked_features_of(dance, options));
  }
  std::vector<DanceFeatures> reference_features;
  for (const DancePositions& professional : set.professionals)
    reference_features.push_back(checked_features_of(professional, options));

  result.time_error = pool(time_errors, frames, options.pooling);
  result.time_error_spread = summarize(time_errors);
  result.pose_error = pool(pose_errors, frames, options.pooling);
  result.pose_error_spread = summarize(pose_errors);
  if (set.has_music_beats) {
    result.beat_align = summarize(beat_aligns).mean;
    result.professional_beat_align = summarize(professional_beat_aligns).mean;
  }
  result.reference_count = set.professionals.size();
  result.joint_map = set.joint_map;

  // A covariance needs two samples on each side: with fewer (one dance and its copies, as in the
  // README's demo) the FIDs stay NaN and the report says why, while TE and PE still stand.
  if (options.geometric) result.smpl_metres_per_unit = reference_features.front().metres_per_unit;
  if (set.amateurs.size() < 2 || set.professionals.size() < 2) return result;
  const Eigen::MatrixXd kinetic = stack(amateur_features, &DanceFeatures::kinetic);
  const Eigen::MatrixXd kinetic_reference = stack(reference_features, &DanceFeatures::kinetic);
  result.fid_k = frechet_feature_distance(kinetic, kinetic_reference, options.fid_normalisation);
  result.fid_k_unscalable = unscalable_dimensions(kinetic, kinetic_reference, options.fid_normalisation);
  if (options.geometric) {
    const Eigen::MatrixXd geometric = stack(amateur_features, &DanceFeatures::geometric);
    const Eigen::MatrixXd geometric_reference = stack(reference_features, &DanceFeatures::geometric);
    result.fid_g = frechet_feature_distance(geometric, geometric_reference, options.fid_normalisation);
    result.fid_g_unscalable = unscalable_dimensions(geometric, geometric_reference, options.fid_normalisation);
  }
  return result;
}

}  // namespace dancepro::eval
