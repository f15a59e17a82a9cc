// One amateur copy: the steps of DESIGN §5.3 in the authors' order of draws.
#include "dancepro/augment/augment_dance.hpp"

#include <cmath>

#include "dancepro/augment/ground_truth.hpp"
#include "dancepro/augment/motion_beats.hpp"
#include "dancepro/augment/temporal_disturbance.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/jacobian_ik.hpp"

namespace dancepro::augment {

DanceAnalysis analyse_dance(const motion::Motion& professional, const AugmentConfig& config) {
  validate(config);
  DanceAnalysis a;
  const int joints = professional.joint_count();
  a.classes = config.spatial.enabled ? bone_classes(professional.skeleton, config.spatial)
                                     : std::vector<BoneClass>(joints, BoneClass::Fixed);
  const int needed = key_count(professional.frames, config.keys);
  if (professional.frames < std::max(needed, 4))
    throw Error(std::to_string(professional.frames) + " frames: too short for " +
                std::to_string(needed) + " key points");
  a.positions = motion::global_positions(professional);
  a.beats = motion_beats(a.positions, professional.frames, joints, config.beats);
  a.keys = key_frames(a.beats, professional.frames, config.keys);
  return a;
}

AmateurDance augment_dance(const motion::Motion& professional, const DanceAnalysis& analysis,
                           const AugmentConfig& config, UniformStream& stream, int ik_threads) {
  const Quirks quirks = quirks_of(config);
  const int frames = professional.frames, joints = professional.joint_count();
  const auto& keys = analysis.keys.frames;

  AmateurDance out;
  out.beats = analysis.beats;
  out.keys = analysis.keys;

  // Steps 4–6. The draws are made even with the spatial part off, so that a seed gives the same
  // shifts either way.
  out.key_weights = draw_spatial_weights(stream, joints, static_cast<int>(keys.size()),
                                         config.spatial.alpha, config.spatial.beta);
  motion::Motion disturbed;
  if (config.spatial.enabled) {
    const auto weights = frame_weights(keys, out.key_weights, joints, frames);
    const Eigen::Vector3d up(config.spatial.up[0], config.spatial.up[1], config.spatial.up[2]);
    const auto targets = blend_positions(analysis.positions, professional.skeleton.parents,
                                         weights, analysis.classes, up);
    disturbed = motion::jacobian_ik(professional, targets, config.ik, ik_threads);
  } else {
    out.key_weights.assign(out.key_weights.size(), 1.0);
    disturbed = professional;
  }

  // Steps 7–8.
  const ShiftedKeys shifted = draw_shifts(stream, keys, frames, config.temporal, quirks);
  out.shift_draws = shifted.draws;
  out.shifts.resize(keys.size());
  for (std::size_t n = 0; n < keys.size(); ++n) out.shifts[n] = shifted.knots[n] - keys[n];
  out.sources = warp_sources(keys, shifted.knots, frames, quirks);
  out.hemisphere_flips = count_hemisphere_flips(disturbed, out.sources);
  out.motion = sample_frames(disturbed, out.sources,
                             quirks == Quirks::Authors ? RotationBlend::Lerp : RotationBlend::Slerp);
  if (quirks == Quirks::Authors) {
    out.gt_index = gt_index_authors(out.sources, &out.gt_last_floored);
  } else {
    out.gt_index = gt_index(keys, shifted.knots, frames);
  }
  return out;
}

AmateurDance augment_dance(const motion::Motion& professional, const AugmentConfig& config,
                           UniformStream& stream, int ik_threads) {
  return augment_dance(professional, analyse_dance(professional, config), config, stream,
                       ik_threads);
}

}  // namespace dancepro::augment
