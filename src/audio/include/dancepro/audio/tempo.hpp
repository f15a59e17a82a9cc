// Global tempo estimation (librosa.feature.tempo with aggregate=np.mean, as beat_track uses it).
//
// The onset envelope is cut into windows of ac_size seconds centred on each frame (padded with
// linear ramps to zero), each window is Hann-weighted and autocorrelated, each autocorrelation is
// scaled to a peak of 1, and the mean over frames is the tempogram. The tempo is the lag that
// maximises log1p(10⁶·tempogram[lag]) + log-prior(bpm(lag)), with a log-normal prior of std_bpm
// octaves around start_bpm, over lags whose bpm = 60·sample_rate/(hop·lag) is below max_tempo.
// All in float64 (autocorrelation by FFT), as librosa.
#pragma once

#include <span>
#include <vector>

namespace dancepro::audio {

struct TempoOptions {
  double start_bpm = 120;  // centre of the prior, > 0
  double std_bpm = 1;      // its standard deviation in octaves, > 0
  double ac_size = 8;      // autocorrelation window in seconds, > 0
  double max_tempo = 320;  // bpm; lags at or above it are excluded; ≤ 0: no limit
};

// The autocorrelation window in frames: ⌊int(ac_size·sample_rate) / hop⌋ (librosa.time_to_frames).
int tempogram_window(double sample_rate, int hop, const TempoOptions& options);

// The mean tempogram: `window` values, index = lag in frames.
std::vector<double> mean_tempogram(std::span<const float> onset, int window);

// Tempo in bpm of an onset envelope at sample_rate/hop frames per second. Throws
// dancepro::Error for non-positive options, and for an envelope shorter than 1 frame.
double estimate_tempo(std::span<const float> onset, double sample_rate, int hop,
                      const TempoOptions& options = {});

}  // namespace dancepro::audio
