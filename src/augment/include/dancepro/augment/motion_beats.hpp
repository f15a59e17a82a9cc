// Motion beats: frames where some joint reverses its direction of travel (DESIGN §5.3 step 2).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dancepro/augment/config.hpp"

namespace dancepro::augment {

// `positions`: frames × joints global joint positions, row-major (motion::global_positions).
// Returns the beat frames, strictly increasing and ending at frames − 1, exactly as the authors'
// `calc_kine_beat` (they start at 0 unless frames − 1 < min_gap, where only frames − 1 is left):
//  * û_{t,j} = unit(X_{t+1,j} − X_{t,j}), m_t = min_j û_{t+1,j}·û_{t,j} for t = 0…T−3 (a joint
//    standing still makes m_t undefined, so t cannot be a beat);
//  * m'_t = m_{t−2}, the first two wrapping from the end (so a beat lies one frame after its turn);
//  * greedy: from B = [0], t = 1…T−2 is a beat when m'_t < threshold and t − last(B) > min_gap;
//    then the last beat is dropped if it lies within min_gap of T − 1, and T − 1 is appended.
// Needs frames >= 4; throws dancepro::Error otherwise.
std::vector<int> motion_beats(std::span<const Eigen::Vector3d> positions, int frames, int joints,
                              const BeatSettings& settings = {});

}  // namespace dancepro::augment
