// Beat Align Score (DESIGN §6.6): how close the dance's kinematic beats (minima of joint speed)
// fall to the music's beats. Not reported by the paper; computed for completeness.
//
// Frames are motion frames at the dance's rate (60 fps); music beats are given as frame indices
// at the same rate (the audio module's beat tracker with the `exact` preset, where music frame t
// is motion frame t). Positions are frames × joints, row-major, in any units.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace dancepro::eval {

enum class BeatAlignVariant {
  // Bailando's calc_ba_score (the default): speed s_t = mean_j ‖p_{t+1,j} − p_{t,j}‖ (T − 1
  // values), Gaussian-smoothed with σ = 5 frames (scipy gaussian_filter1d: reflect, truncate 4);
  // motion beats are its strict local minima (order 1); the score averages over the music beats
  // that fall inside the T − 1 speed samples.
  Bailando,
  // The AIST++/FACT calculate_beat_scores: speed e_t = Σ_j ‖p_{t,j} − p_{t−1,j}‖ with e_0 = 0
  // (T values), unsmoothed; motion beats are minima of order 10; the score averages over the
  // motion beats, each against its nearest music beat (music beats in [0, T)), and is 0 without
  // motion beats or music beats.
  Aist,
};

// Kinematic beats (frame indices, ascending) of `joints` (indices into the joint axis).
// Throws dancepro::Error for bad shapes or fewer than 2 frames.
std::vector<int> motion_beats(std::span<const Eigen::Vector3d> positions, int joint_count,
                              std::span<const int> joints,
                              BeatAlignVariant variant = BeatAlignVariant::Bailando);

// The score of one dance of `motion_frames` frames, given its music beats and its motion beats
// (from motion_beats with the same variant), with the Gaussian width σ in frames (3 in both
// reference codes). In [0, 1]. Bailando: throws if no music beat lies inside the speed range
// (the reference code divides by zero), and scores 0 when there is no motion beat (where the
// reference code fails on an empty minimum).
double beat_align_score(std::span<const int> music_beats, std::span<const int> kinematic_beats,
                        int motion_frames, BeatAlignVariant variant = BeatAlignVariant::Bailando,
                        double sigma = 3.0);

// scipy.ndimage.gaussian_filter1d(x, sigma, mode='reflect', truncate=4.0): the smoothing of the
// Bailando variant, exposed so that it can be checked on its own.
std::vector<double> gaussian_filter_reflect(std::span<const double> x, double sigma);

}  // namespace dancepro::eval
