// Mel power spectrograms (librosa.feature.melspectrogram with power=2).
#pragma once

#include <span>

#include "dancepro/audio/mel_filterbank.hpp"
#include "dancepro/audio/spectrogram.hpp"
#include "dancepro/audio/stft.hpp"

namespace dancepro::audio {

// n_mels × stft_frame_count(n) mel power: the filterbank applied to each frame's |X|². Computed
// frame by frame, so the full (n_fft/2 + 1) × frames power spectrogram is never held.
// Throws dancepro::Error as check_stft_input and mel_filterbank do.
Spectrogram mel_spectrogram(std::span<const float> samples, double sample_rate,
                            const StftOptions& stft, const MelOptions& mel);

// The filterbank applied to a power spectrogram that is already computed (n_bins × frames).
Spectrogram apply_filterbank(const MelFilterbank& filterbank, const Spectrogram& power);

}  // namespace dancepro::audio
