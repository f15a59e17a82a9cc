// Temporal disturbance (DESIGN §5.3 step 7): the inner key points are shifted, time is warped by
// the monotone piecewise-linear map through (k_n, k'_n), and the amateur is the professional
// sampled at the warped times (rotations interpolated, the root linearly).
#pragma once

#include <span>
#include <vector>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/random_stream.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::augment {

struct ShiftedKeys {
  // k'_n, one per key frame: k'_0 = 0 and k'_{K−1} = T − 1, strictly increasing in between.
  std::vector<double> knots;
  int draws = 0;  // attempts used (each draws K − 2 values); 0 when the temporal part is off
};

// Shifts the interior key frames by alpha·tanh(U(−3,3)) + beta and redraws all of them until the
// result is acceptable:
//  Quirks::Dancepro: k_0 < k_1 + δ_1 < … < k_{K−1}, checked before any sorting, so a draw whose
//                    shifted keys cross is rejected;
//  Quirks::Authors:  the shifted keys are sorted first and then checked for strict increase and
//                    for lying in [0, T) (crossings re-pair, and the check never fires).
// With settings.enabled false the knots are the key frames and nothing is drawn. Throws
// dancepro::Error after settings.max_draws rejected attempts.
ShiftedKeys draw_shifts(UniformStream& stream, std::span<const int> key_frames, int frames,
                        const TemporalSettings& settings, Quirks quirks);

// The warp: for each amateur frame t, the fractional professional frame s_t = f(t) it shows.
// f is linear between (k_n, k'_n) and (k_{n+1}, k'_{n+1}). Quirks::Dancepro evaluates it exactly
// at the knots; Quirks::Authors as scipy's interp1d does (the segment left of a knot, so a knot
// may be off by rounding). s_t is kept inside [0, T − 1] (the authors' code would index past the
// end if rounding put s_{T−1} above T − 1).
std::vector<double> warp_sources(std::span<const int> key_frames, std::span<const double> knots,
                                 int frames, Quirks quirks);

enum class RotationBlend {
  Slerp,  // shortest-arc slerp (hemisphere aligned): unit rotations in, unit rotations out
  Lerp,   // the authors' component-wise blend (1 − w)·q_a + w·q_b: no sign check, not unit
};

// A motion with sources.size() frames: frame t is `motion` at fractional frame s = sources[t]
// (0 <= s <= frames − 1): a = ⌊s⌋, b = ⌈s⌉, w = s − a; the frame is copied when a = b, else the
// rotations are blended as `blend` says and the root position is (b − s)·r_a + (s − a)·r_b.
// Used for the warp (sources from warp_sources) and to bring an amateur back into music time
// (sources = its gt_index).
motion::Motion sample_frames(const motion::Motion& motion, std::span<const double> sources,
                             RotationBlend blend);

// The number of sampled frames at which some joint's two neighbouring rotations lie in opposite
// hemispheres (q_a·q_b < 0): the frames that the authors' lerp distorts.
int count_hemisphere_flips(const motion::Motion& motion, std::span<const double> sources);

}  // namespace dancepro::augment
