#include "dancepro/audio/mel_filterbank.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

// Slaney's scale (librosa.hz_to_mel, htk=False): 200/3 Hz per mel up to 1 kHz, then 27 mels per
// factor 6.4. The constants and their order of evaluation are librosa's.
constexpr double kSlaneyHzPerMel = 200.0 / 3;
constexpr double kSlaneyLogHz = 1000.0;
constexpr double kSlaneyLogMel = (kSlaneyLogHz - 0.0) / kSlaneyHzPerMel;
const double kSlaneyLogStep = std::log(6.4) / 27.0;

}  // namespace

double hz_to_mel(double hz, MelScale scale) {
  if (scale == MelScale::Htk) return 2595.0 * std::log10(1.0 + hz / 700.0);
  if (hz >= kSlaneyLogHz) return kSlaneyLogMel + std::log(hz / kSlaneyLogHz) / kSlaneyLogStep;
  return (hz - 0.0) / kSlaneyHzPerMel;
}

double mel_to_hz(double mel, MelScale scale) {
  if (scale == MelScale::Htk) return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0);
  if (mel >= kSlaneyLogMel) return kSlaneyLogHz * std::exp(kSlaneyLogStep * (mel - kSlaneyLogMel));
  return 0.0 + kSlaneyHzPerMel * mel;
}

std::vector<double> mel_frequencies(int count, double fmin, double fmax, MelScale scale) {
  if (count < 1) return {};
  const double low = hz_to_mel(fmin, scale);
  const double high = hz_to_mel(fmax, scale);
  std::vector<double> hz(static_cast<std::size_t>(count));
  // numpy.linspace: i·step + start, the last point set to stop exactly.
  const double step = count > 1 ? (high - low) / (count - 1) : 0.0;
  for (int i = 0; i < count; ++i) hz[i] = mel_to_hz(i * step + low, scale);
  if (count > 1) hz.back() = mel_to_hz(high, scale);
  return hz;
}

Spectrogram MelFilterbank::dense() const {
  Spectrogram out = Spectrogram::Zero(n_mels, n_bins);
  for (int b = 0; b < n_mels; ++b)
    for (int j = offset[b]; j < offset[b + 1]; ++j) out(b, first_bin[b] + (j - offset[b])) = weights[j];
  return out;
}

void MelFilterbank::apply(const float* power, float* out) const {
  for (int b = 0; b < n_mels; ++b) {
    const float* w = weights.data() + offset[b];
    const float* p = power + first_bin[b];
    const int count = offset[b + 1] - offset[b];
    // Eight independent partial sums let the compiler vectorise without reassociating.
    float lanes[8] = {};
    int k = 0;
    for (; k + 8 <= count; k += 8)
      for (int j = 0; j < 8; ++j) lanes[j] += w[k + j] * p[k + j];
    float sum = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
                ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
    for (; k < count; ++k) sum += w[k] * p[k];
    out[b] = sum;
  }
}

MelFilterbank mel_filterbank(double sample_rate, int n_fft, const MelOptions& options) {
  const double fmax = options.fmax > 0 ? options.fmax : sample_rate / 2;
  if (!(sample_rate > 0)) throw Error("mel filterbank: sample rate must be positive");
  if (n_fft < 2) throw Error("mel filterbank: n_fft must be at least 2");
  if (options.n_mels < 1) throw Error("mel filterbank: n_mels must be at least 1");
  if (!(options.fmin >= 0 && options.fmin < fmax && fmax <= sample_rate / 2))
    throw Error("mel filterbank: need 0 <= fmin < fmax <= sample_rate/2, got fmin " +
                std::to_string(options.fmin) + ", fmax " + std::to_string(fmax));

  const int n_mels = options.n_mels;
  const int n_bins = n_fft / 2 + 1;
  // np.fft.rfftfreq(n_fft, d=1/sr): k · (1 / (n_fft · (1/sr))).
  const double bin_hz = 1.0 / (n_fft * (1.0 / sample_rate));
  const std::vector<double> mel_f = mel_frequencies(n_mels + 2, options.fmin, fmax, options.scale);

  MelFilterbank fb;
  fb.n_mels = n_mels;
  fb.n_bins = n_bins;
  fb.offset.push_back(0);
  std::vector<float> band(static_cast<std::size_t>(n_bins));
  for (int i = 0; i < n_mels; ++i) {
    const double lower_width = mel_f[i + 1] - mel_f[i];
    const double upper_width = mel_f[i + 2] - mel_f[i + 1];
    const double enorm = 2.0 / (mel_f[i + 2] - mel_f[i]);
    int first = -1, last = -1;
    for (int k = 0; k < n_bins; ++k) {
      const double f = k * bin_hz;
      // librosa: ramps = mel_f − f; lower = −ramps[i]/fdiff[i]; upper = ramps[i+2]/fdiff[i+1];
      // weight = float32(max(0, min(lower, upper))), then float32(weight · enorm) for Slaney.
      const double lower = -(mel_f[i] - f) / lower_width;
      const double upper = (mel_f[i + 2] - f) / upper_width;
      float w = static_cast<float>(std::max(0.0, std::min(lower, upper)));
      if (options.norm == MelNorm::Slaney) w = static_cast<float>(static_cast<double>(w) * enorm);
      band[k] = w;
      if (w != 0.0f) {
        if (first < 0) first = k;
        last = k;
      }
    }
    // An empty band (more bands than the bins resolve) keeps no weights and stays 0.
    fb.first_bin.push_back(std::max(first, 0));
    if (first >= 0) fb.weights.insert(fb.weights.end(), band.begin() + first, band.begin() + last + 1);
    fb.offset.push_back(static_cast<int>(fb.weights.size()));
  }
  return fb;
}

}  // namespace dancepro::audio
