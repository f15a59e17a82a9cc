// Key points: evenly spaced frames snapped to motion beats (DESIGN §5.3 step 3).
#pragma once

#include <span>
#include <vector>

#include "dancepro/augment/config.hpp"

namespace dancepro::augment {

struct KeyFrames {
  std::vector<int> frames;  // strictly increasing; frames.front() = 0, frames.back() = T − 1
  bool snapped = true;      // false: the all-or-nothing fallback to the unsnapped positions ran
};

// The number of key points of a T-frame dance: max(min_count, ⌊T / spacing⌋).
int key_count(int frames, const KeySettings& settings = {});

// The authors' snapping: nominal positions f_n = n·(T−1)/(K−1); for each n, r = round(f_n) (half
// to even) and a beat pointer c that is never reset advances to the first beat >= r; the key is
// B[c] if B[c] = r, else B[c−1] if c − 1 > 0 and it is strictly closer to f_n, else B[c]. If the
// distinct keys are fewer than K, all are replaced by ⌊f_n⌋.
// `beats` as from motion_beats (increasing, last = frames − 1). Throws dancepro::Error when the
// dance has fewer frames than key points (no strictly increasing set of K frames exists).
KeyFrames key_frames(std::span<const int> beats, int frames, const KeySettings& settings = {});

}  // namespace dancepro::augment
