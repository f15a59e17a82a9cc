// Short-time Fourier transform power spectra, with librosa's framing (librosa.stft).
//
// Frame t covers samples [t·hop − n_fft/2, t·hop + n_fft/2) when centred (librosa's default),
// [t·hop, t·hop + n_fft) otherwise. Samples outside the signal are the padding: zeros
// (librosa ≥ 0.9's default, pad_mode="constant") or the signal mirrored about its end samples
// without repeating them (numpy's "reflect", librosa 0.8.1's default and the authors' code).
// The window is a periodic Hann window of win_length samples (scipy.signal.get_window("hann",
// win_length, fftbins=True)), zero-padded to n_fft, centred.
//
// Precision: librosa windows and transforms in float64 and keeps complex64. Here frames are
// windowed and transformed in float32, two frames per complex FFT (real_fft.hpp), which halves
// the cost of the front end's largest step. On every golden case the mel power agrees with
// librosa's to 1.2e-5 relative wherever it is above 1e-6 of its maximum (the parity bound is
// 1e-4); per bin, against float64 transforms, a frame of quiet noise paired with a loud one (the
// pairing's worst case) stays within 3e-5.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

enum class Padding { Zero, Reflect };

struct StftOptions {
  int n_fft = 2048;     // FFT length in samples; the spectrum has n_fft/2 + 1 bins
  int hop = 512;        // samples between frame starts
  int win_length = 0;   // Hann window length, ≤ n_fft; 0 means n_fft
  bool center = true;   // frames centred on t·hop (padding n_fft/2 on each side)
  Padding padding = Padding::Zero;
};

// 1 + ⌊n/hop⌋ frames when centred, 1 + ⌊(n − n_fft)/hop⌋ otherwise (0 if n < n_fft).
std::int64_t stft_frame_count(std::int64_t n_samples, const StftOptions& options);

// The n_fft analysis window (periodic Hann of win_length, zero-padded and centred), computed as
// scipy does: 0.5 + 0.5·cos(−π + 2πn/win_length).
std::vector<double> stft_window(const StftOptions& options);

// Throws dancepro::Error for options that are out of range, or a signal shorter than one window
// (n_fft samples: librosa warns there, and a reflect-padded frame needs n_fft/2 + 1 samples).
void check_stft_input(std::int64_t n_samples, const StftOptions& options);

// Calls `consume(t, power)` for each frame t = 0, 1, … in order, with `power` its n_fft/2 + 1
// power values |X_t[k]|² (valid only during the call). This is the one pass over the signal that
// stft_power and mel_spectrogram are made of; it holds one frame at a time.
void for_each_power_frame(std::span<const float> samples, const StftOptions& options,
                          const std::function<void(std::int64_t, std::span<const float>)>& consume);

// The power spectrogram: (n_fft/2 + 1) × frames, |X|² = np.abs(librosa.stft(...))**2.
Spectrogram stft_power(std::span<const float> samples, const StftOptions& options);

}  // namespace dancepro::audio
