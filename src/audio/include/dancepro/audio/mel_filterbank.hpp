// Mel scales and the triangular mel filterbank (librosa.mel_frequencies, librosa.filters.mel).
//
// Slaney's scale (librosa's default, htk=False) is linear below 1 kHz (200/3 Hz per mel) and
// logarithmic above (27 mels per factor 6.4); HTK's is 2595·log10(1 + f/700). Band i is a
// triangle over the FFT bin frequencies from mel point i to mel point i + 2 (n_mels + 2 points
// equally spaced in mel from fmin to fmax), peaking at point i + 1. Slaney normalisation scales
// each triangle by 2/(f_{i+2} − f_i), so that each band has unit area in Hz (approximately
// constant energy per band); MelNorm::None leaves peaks at 1.
//
// Weights are computed in float64 with librosa's expressions and order of operations and stored
// as float32, as librosa stores them. Each band touches only a few consecutive bins, so the
// filterbank is stored as one run of bins per band: applying it costs about 2·(n_fft/2 + 1)
// multiply-adds per frame instead of n_mels·(n_fft/2 + 1).
#pragma once

#include <vector>

#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

enum class MelScale { Slaney, Htk };
enum class MelNorm { Slaney, None };

double hz_to_mel(double hz, MelScale scale = MelScale::Slaney);
double mel_to_hz(double mel, MelScale scale = MelScale::Slaney);

// `count` frequencies (Hz) equally spaced in mel from fmin to fmax inclusive (numpy.linspace).
std::vector<double> mel_frequencies(int count, double fmin, double fmax,
                                    MelScale scale = MelScale::Slaney);

struct MelOptions {
  int n_mels = 128;
  double fmin = 0;   // Hz
  double fmax = 0;   // Hz; 0 means sample_rate / 2
  MelScale scale = MelScale::Slaney;
  MelNorm norm = MelNorm::Slaney;
};

// band b has weights[offset[b] + j] on bin first_bin[b] + j, for j < offset[b + 1] − offset[b];
// every other weight of the band is zero.
struct MelFilterbank {
  int n_mels = 0;
  int n_bins = 0;                // n_fft/2 + 1
  std::vector<int> first_bin;    // n_mels
  std::vector<int> offset;       // n_mels + 1
  std::vector<float> weights;

  // The dense n_mels × n_bins matrix (librosa.filters.mel's array).
  Spectrogram dense() const;
  // mel(b) = Σ_k weight(b, k) · power[k], for one frame of n_bins values; out has n_mels values.
  void apply(const float* power, float* out) const;
};

// Throws dancepro::Error for n_mels < 1, n_fft < 2, or frequencies outside 0 ≤ fmin < fmax ≤
// sample_rate/2.
MelFilterbank mel_filterbank(double sample_rate, int n_fft, const MelOptions& options);

}  // namespace dancepro::audio
