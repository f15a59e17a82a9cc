#include "dancepro/audio/mel_spectrogram.hpp"

#include "dancepro/io/error.hpp"

namespace dancepro::audio {

Spectrogram mel_spectrogram(std::span<const float> samples, double sample_rate,
                            const StftOptions& stft, const MelOptions& mel) {
  const MelFilterbank filterbank = mel_filterbank(sample_rate, stft.n_fft, mel);
  check_stft_input(static_cast<std::int64_t>(samples.size()), stft);
  Spectrogram out(filterbank.n_mels, stft_frame_count(static_cast<std::int64_t>(samples.size()), stft));
  for_each_power_frame(samples, stft, [&](std::int64_t t, std::span<const float> power) {
    filterbank.apply(power.data(), out.col(t).data());
  });
  return out;
}

Spectrogram apply_filterbank(const MelFilterbank& filterbank, const Spectrogram& power) {
  if (power.rows() != filterbank.n_bins)
    throw Error("mel filterbank: expects " + std::to_string(filterbank.n_bins) +
                " frequency bins per frame, the spectrogram has " + std::to_string(power.rows()));
  Spectrogram out(filterbank.n_mels, power.cols());
  for (Eigen::Index t = 0; t < power.cols(); ++t)
    filterbank.apply(power.col(t).data(), out.col(t).data());
  return out;
}

}  // namespace dancepro::audio
