// The metrics of DESIGN §6.7 over a set of dances against their professional sources: for the
// untouched amateur input (the reference an enhanced result is compared with, and the
// faithfulness check of the augmentation, whose copies should reproduce the shared amateur_val
// numbers) and for what `enhance` made of it.
//
// TimeError compares each dance's alignment with its gt_index: the identity for the untouched
// input (amateur frame j at music frame j), the predicted alignment for an enhanced dance
// (AmateurDanceData::alignment). Poses are compared at the same frame index: the untouched input
// as it is, an enhanced dance in music time, which is what it is in.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "dancepro/eval/beat_align.hpp"
#include "dancepro/eval/position_set.hpp"
#include "dancepro/eval/frechet_distance.hpp"
#include "dancepro/eval/kinetic_features.hpp"
#include "dancepro/eval/smpl_joint_map.hpp"
#include "dancepro/eval/summary.hpp"

namespace dancepro::eval {

// Which positions PoseError compares (§6.7 `--pose-space`).
enum class PoseSpace {
  RootCentred,  // root translation removed, root rotation kept (default)
  Global,       // FK positions with the root trajectory
};

struct EvalOptions {
  PoseSpace pose_space = PoseSpace::RootCentred;
  bool pose_include_root = false;  // §6.7 `--joints 21`: the root too (0 error when root-centred)
  Pooling pooling = Pooling::PerDance;  // §6.7 `--pool frames`, for TimeError and PoseError
  // FID_k features; frame_time is taken from each dance. `legacy_energy_expenditure` is
  // §6.7 `--legacy-ee`.
  KineticFeatureOptions kinetic;
  FeatureNormalisation fid_normalisation = FeatureNormalisation::Reference;  // §6.7 `--norm`
  bool geometric = true;  // also FID_g
  SmplRoles smpl_roles = default_smpl_roles();  // FID_g joints
  // Beat Align Score (when the set has music beats), over the 21 canonical joints' global
  // positions; §6.7 `--ba-variant`.
  BeatAlignVariant beat_align = BeatAlignVariant::Bailando;
};

struct DanceMetrics {
  std::string name;
  std::int64_t frames = 0;
  double time_error = 0;  // frames
  double pose_error = 0;  // skeleton units
  // Beat Align Score of the amateur and of its professional against the song's beats; NaN
  // without music beats.
  double beat_align = std::numeric_limits<double>::quiet_NaN();
  double professional_beat_align = std::numeric_limits<double>::quiet_NaN();
};

struct SetMetrics {
  std::vector<DanceMetrics> dances;  // in the set's order
  double time_error = 0;             // aggregated with options.pooling
  Summary time_error_spread;         // over dances
  double pose_error = 0;
  Summary pose_error_spread;
  // Means over dances of DanceMetrics::beat_align and professional_beat_align (NaN without
  // music beats): the professional value is what timing-faithful dancing scores on these songs.
  double beat_align = std::numeric_limits<double>::quiet_NaN();
  double professional_beat_align = std::numeric_limits<double>::quiet_NaN();
  // The amateur dances vs PositionSet::professionals; NaN with fewer than 2 dances on either side.
  double fid_k = std::numeric_limits<double>::quiet_NaN();
  double fid_g = std::numeric_limits<double>::quiet_NaN();  // NaN unless options.geometric
  // Feature dimensions that make the FID meaningless (frechet_distance.hpp,
  // unscalable_dimensions): FID_g relations that no reference dance shows, for instance.
  std::vector<int> fid_k_unscalable;
  std::vector<int> fid_g_unscalable;
  std::size_t reference_count = 0;  // professional dances
  std::string joint_map;            // PositionSet::joint_map
  double smpl_metres_per_unit = std::numeric_limits<double>::quiet_NaN();  // FID_g's scale (1st dance)
};

// The metrics of every amateur of `set` (FID: against all of set.professionals; NaN with fewer
// than 2 amateurs or 2 professionals, which a covariance needs).
SetMetrics evaluate_set(const PositionSet& set, const EvalOptions& options = {});

}  // namespace dancepro::eval
