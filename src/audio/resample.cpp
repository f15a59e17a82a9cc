#include "dancepro/audio/resample.hpp"

#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

#ifdef DANCEPRO_WITH_SOXR
#include <soxr.h>
#endif

namespace dancepro::audio {

bool have_resampler() {
#ifdef DANCEPRO_WITH_SOXR
  return true;
#else
  return false;
#endif
}

std::vector<float> resample(std::span<const float> samples, double from_rate, double to_rate) {
  if (!(from_rate > 0) || !(to_rate > 0) || !std::isfinite(from_rate) || !std::isfinite(to_rate))
    throw Error("resample: sample rates must be positive, got " + std::to_string(from_rate) +
                " and " + std::to_string(to_rate));
  if (from_rate == to_rate || samples.empty()) return {samples.begin(), samples.end()};
  // librosa.resample: n_out = ceil(n · ratio), then fix_length to exactly that.
  const auto n_out = static_cast<std::size_t>(std::ceil(samples.size() * (to_rate / from_rate)));
#ifdef DANCEPRO_WITH_SOXR
  std::vector<float> out(n_out + 64);  // soxr may deliver a few more; fix_length trims
  const soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  const soxr_quality_spec_t quality = soxr_quality_spec(SOXR_HQ, 0);
  std::size_t done_in = 0, done_out = 0;
  const soxr_error_t error = soxr_oneshot(from_rate, to_rate, 1, samples.data(), samples.size(),
                                          &done_in, out.data(), out.size(), &done_out, &io,
                                          &quality, nullptr);
  if (error) throw Error(std::string("resample: libsoxr failed: ") + error);
  out.resize(done_out);
  out.resize(n_out, 0.0f);
  return out;
#else
  (void)n_out;
  throw Error("resample: this build has no resampler (configured with DANCEPRO_WITH_SOXR=OFF), "
              "so it cannot convert " + std::to_string(from_rate) + " Hz to " +
              std::to_string(to_rate) + " Hz");
#endif
}

Audio resample(const Audio& audio, double to_rate) {
  return Audio{resample(audio.samples, audio.sample_rate, to_rate), to_rate};
}

}  // namespace dancepro::audio
