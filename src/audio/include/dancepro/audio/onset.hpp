// Onset strength (librosa.onset.onset_strength given a dB spectrogram S).
//
// envelope[j] = aggregate over bands f of max(0, S[f, j + lag] − R[f, j]), where R is S, or S
// max-filtered across max_size neighbouring bands (SuperFlux); then `lag` zeros are put in front
// — plus n_fft/(2·hop) more when centred, to undo the STFT's framing delay — and the result is
// cut to S's frame count. With the defaults (lag 1, centred, n_fft 2048) and hop 735 that is
// onset[t] = mean_f max(0, S[f, t−1] − S[f, t−2]), onset[0] = onset[1] = 0.
//
// float32 as librosa: the mean adds the bands in order, sequentially, then divides by their
// number; the median of an even count is the mean of the two middle values.
#pragma once

#include <vector>

#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

enum class OnsetAggregate { Mean, Median };

struct OnsetOptions {
  int hop = 512;          // the spectrogram's hop in samples (for the centring shift)
  int lag = 1;            // frames between the compared spectra, ≥ 1
  int max_size = 1;       // bands of the max filter on the reference, ≥ 1 (1: none)
  bool center = true;     // shift by n_fft/(2·hop) frames
  int n_fft = 2048;       // librosa uses its default 2048 here even when S came from another n_fft
  OnsetAggregate aggregate = OnsetAggregate::Mean;
};

// One value per column of `db` (bands × frames). Throws dancepro::Error for lag, max_size, hop or
// n_fft < 1.
std::vector<float> onset_strength(const Spectrogram& db, const OnsetOptions& options);

}  // namespace dancepro::audio
