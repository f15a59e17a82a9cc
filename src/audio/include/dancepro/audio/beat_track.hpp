// Beat tracking by dynamic programming (Ellis 2007), with librosa 0.10.2's beat_track semantics.
//
// 1. The tempo is estimated (tempo.hpp) unless given, and turned into a beat period of
//    round(60·fps/bpm) frames.
// 2. The onset envelope is divided by its standard deviation (float32, as numpy) and smoothed
//    with a Gaussian of ±period frames (σ = period/32): the local score.
// 3. The DP: cumscore[i] = local[i] + max over predecessors p ∈ [i − 2·period, i − round(period/2)]
//    of cumscore[p] − tightness·(log(i − p) − log(period))²; leading frames below 1% of the
//    largest local score start no chain.
// 4. The last beat is the last local maximum of cumscore that reaches half the median of all its
//    local maxima; the beats are its chain of predecessors.
// 5. Trimming: frames at either end whose local score is at or below a threshold lose their
//    beat; with trim the threshold is half the RMS of the beats' local scores smoothed by a
//    5-point Hann window (librosa 0.10.2 takes that RMS over beats + 2 values: its "same"
//    convolution keeps two extra tail values), without trim it is 0.
// Kept from librosa as it is: the local score never includes onset[0] (an off-by-one in 0.10.2's
// convolution; onset[0] is 0 after centring anyway), the DP runs in float64 with tightness
// rounded to float32, ties go to the nearest predecessor.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dancepro/audio/tempo.hpp"

namespace dancepro::audio {

struct BeatOptions {
  double tightness = 100;     // how strictly beats keep the period, > 0
  bool trim = true;           // drop weak leading and trailing beats
  std::optional<double> bpm;  // use this tempo instead of estimating it
  TempoOptions tempo;         // for the estimate (start_bpm 120 etc.)
};

struct BeatTrack {
  double tempo_bpm = 0;                    // 0 when the envelope has no onsets
  std::vector<std::int64_t> beat_frames;   // increasing frame indices
};

// Beats of an onset envelope at sample_rate/hop frames per second. An all-zero envelope gives
// tempo 0 and no beats, as librosa. Throws dancepro::Error for tightness ≤ 0, a bpm ≤ 0, or a
// beat period under two frames.
BeatTrack beat_track(std::span<const float> onset, double sample_rate, int hop,
                     const BeatOptions& options = {});

}  // namespace dancepro::audio
