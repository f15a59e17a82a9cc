// How early or late a dance moves on each beat of its song: the numbers `enhance --report` shows
// per beat (and the dancer's feedback builds on).
//
// Two measures, both in milliseconds, + = late:
//  * from the DTW path: music frame b (a beat) is performed at input frame m̂(b), so the dancer
//    is (m̂(b) − b) / fps late on it — what the alignment corrects;
//  * kinematic: the dance's own beats (local minima of its joint speed, eval::motion_beats,
//    DESIGN §6.6) against the music beats: the nearest kinematic beat within half the beat
//    period, minus the beat — measured on the input and on the output.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace dancepro::pipeline {

struct BeatTiming {
  double time_s = 0;                  // the beat, from the start of the dance
  double path_ms = 0;                 // from the alignment path
  std::optional<double> before_ms;    // the input's nearest kinematic beat; none within the window
  std::optional<double> after_ms;     // the output's
};

// `music_beats`, `matched` (m̂: the fractional input frame of each music frame) and the kinematic
// beats are frames at `fps`. The window is half the median spacing of the music beats (or 0.25 s
// with fewer than two beats). Throws dancepro::Error for a beat outside `matched`.
std::vector<BeatTiming> beat_timing(std::span<const int> music_beats, std::span<const double> matched,
                                    std::span<const int> kinematic_before, std::span<const int> kinematic_after,
                                    double fps);

struct TimingSummary {
  double mean_abs_ms = 0;   // over the beats that have a value
  double within_50ms = 0;   // share of those within ±50 ms
  int beats = 0;            // how many have a value
};
// Of the path, the before or the after column.
enum class TimingColumn { Path, Before, After };
TimingSummary summarize_timing(std::span<const BeatTiming> beats, TimingColumn column);

}  // namespace dancepro::pipeline
