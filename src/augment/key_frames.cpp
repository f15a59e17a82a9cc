// Key points: the authors' beat snapping with its non-reset pointer and all-or-nothing fallback.
#include "dancepro/augment/key_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {

int key_count(int frames, const KeySettings& settings) {
  return std::max(settings.min_count, frames / settings.spacing);
}

KeyFrames key_frames(std::span<const int> beats, int frames, const KeySettings& settings) {
  const int count = key_count(frames, settings);
  if (frames < count)
    throw Error(std::to_string(frames) + " frames: too short for " + std::to_string(count) +
                " key points");
  if (beats.empty() || beats.back() != frames - 1)
    throw Error("key_frames: the beats must end at the last frame");

  // numpy.linspace(0, T − 1, K): n·step, with the last value set to the stop exactly.
  const double step = static_cast<double>(frames - 1) / (count - 1);
  std::vector<double> nominal(static_cast<std::size_t>(count));
  for (int n = 0; n < count; ++n) nominal[n] = n * step;
  nominal.back() = frames - 1;

  KeyFrames keys;
  std::size_t c = 0;
  for (const double f : nominal) {
    const int rounded = static_cast<int>(std::nearbyint(f));  // half to even, as np.round
    while (c < beats.size() && beats[c] < rounded) ++c;
    if (c == beats.size()) break;  // unreachable: the last beat is frames − 1
    int key = beats[c];
    if (key != rounded && c > 1 && std::abs(beats[c - 1] - f) < std::abs(beats[c] - f))
      key = beats[c - 1];
    keys.frames.push_back(key);
  }
  // sorted(set(...), key=beat_list.index): distinct, in beat order.
  std::sort(keys.frames.begin(), keys.frames.end());
  keys.frames.erase(std::unique(keys.frames.begin(), keys.frames.end()), keys.frames.end());
  if (static_cast<int>(keys.frames.size()) < count) {
    keys.snapped = false;
    keys.frames.clear();
    for (const double f : nominal) keys.frames.push_back(static_cast<int>(f));  // ⌊f⌋, f >= 0
  }
  return keys;
}

}  // namespace dancepro::augment
