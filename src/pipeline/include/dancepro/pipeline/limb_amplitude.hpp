// How much larger or smaller the enhanced movement of each limb is than the dancer's own
// (`enhance --feedback`, docs/feedback.md §Amplitude): per beat interval of the song and overall,
// enhanced over input, 1 = the same.
//
// The measure. A limb is a chain from a base joint to an end effector (kFeedbackLimbs). Per frame
// its vector v = B⁻¹ (p_effector − p_base) is the effector's position relative to the base in the
// body frame B of that frame (x from the right to the left hip, y from the hips towards spine1
// made orthogonal to x, z = x × y), so that neither walking nor turning counts as limb movement.
// Over an interval of frames the limb's extent is the RMS distance of v from its mean over the
// interval, E = √(mean ‖v − v̄‖²), in the dance's units: the radius of the region the effector
// sweeps. Scaling the effector's path about any point by s scales E by s.
//
// Enhanced and input are compared on the same movement: the output at music frame j against the
// input at the frame it performs there (m̂(j), the alignment path), so that retiming alone gives 1.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "dancepro/pipeline/canonical_track.hpp"

namespace dancepro::pipeline {

struct FeedbackLimb {
  std::string_view key;    // as the feedback file names it
  std::string_view label;  // as a person reads it
  int base = 0;            // canonical joints (canonical.hpp)
  int effector = 0;
};

// The five limbs, in the order the file and the picture list them: each arm from the shoulder
// joint (role left_arm) to the wrist (left_hand), each leg from the hip (left_up_leg) to the
// ankle (left_foot), the spine from the hips to the head. Wrists and ankles rather than the tips:
// tips are often End Sites or synthesised (canonical_rig.hpp), and then move with the wrist.
inline constexpr std::array<FeedbackLimb, 5> kFeedbackLimbs = {{
    {"left_arm", "left arm", 13, 15},
    {"right_arm", "right arm", 17, 19},
    {"left_leg", "left leg", 1, 3},
    {"right_leg", "right leg", 5, 7},
    {"spine_head", "spine and head", 0, 12},
}};

// v per frame of `track` (see above). A degenerate body frame (hips on one point) falls back to
// the world's axes.
std::vector<Eigen::Vector3d> limb_vectors(const CanonicalTrack& track, const FeedbackLimb& limb);

// E of vectors [first, end): 0 for fewer than two.
double limb_extent(std::span<const Eigen::Vector3d> vectors, int first, int end);

// The mean length of the left thigh plus shin over the track's frames: the unit of `still`.
double leg_length(const CanonicalTrack& track);

struct AmplitudeInterval {
  int first = 0, end = 0;             // 60-fps music frames [first, end)
  double input_extent = 0, output_extent = 0;
  // output / input; none where the input's extent is below `still` (a ratio of noise) or the
  // output does not move at all (0 is no ratio the file can carry).
  std::optional<double> ratio;
};

struct LimbAmplitude {
  int limb = 0;                       // index into kFeedbackLimbs
  // Σ output extents / Σ input extents over the intervals (the ratio of the mean extents per
  // interval); none where the input's mean extent is below `still` or the output never moves.
  std::optional<double> ratio;
  std::vector<AmplitudeInterval> intervals;
};

// Per limb, per interval [bounds[k], bounds[k+1]) of frames of `input_performed` (the input at
// m̂(j) for each music frame j: track_at_frames) and `output` (music frames), both at one rate and
// of equal length. `still`: the input's extent in the dance's units below which the limb counts
// as held still (no ratio). Throws dancepro::Error for tracks of different lengths or bounds that are not
// ascending within them.
std::vector<LimbAmplitude> limb_amplitudes(const CanonicalTrack& input_performed, const CanonicalTrack& output,
                                           std::span<const int> bounds, double still);

}  // namespace dancepro::pipeline
