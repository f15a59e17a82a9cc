#include "dancepro/audio/onset.hpp"

#include <algorithm>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

// scipy.ndimage.maximum_filter1d(S, size, axis=bands), mode "reflect" (d c b a | a b c d | d c b
// a), origin 0: band f sees bands f − size/2 … f − size/2 + size − 1.
Spectrogram max_filter_bands(const Spectrogram& s, int size) {
  const Eigen::Index bands = s.rows();
  auto mirrored = [bands](Eigen::Index f) {
    while (f < 0 || f >= bands) f = f < 0 ? -f - 1 : 2 * bands - f - 1;
    return f;
  };
  Spectrogram out(s.rows(), s.cols());
  for (Eigen::Index t = 0; t < s.cols(); ++t)
    for (Eigen::Index f = 0; f < bands; ++f) {
      float m = s(mirrored(f - size / 2), t);
      for (int k = 1; k < size; ++k) m = std::max(m, s(mirrored(f - size / 2 + k), t));
      out(f, t) = m;
    }
  return out;
}

// np.median of float32 values: the middle value, or the float32 mean of the two middle ones.
float median(std::vector<float>& values) {
  const std::size_t n = values.size();
  const auto upper = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(values.begin(), upper, values.end());
  if (n % 2 == 1) return *upper;
  const float high = *upper;
  const float low = *std::max_element(values.begin(), upper);
  return (0.0f + low + high) / 2.0f;
}

}  // namespace

std::vector<float> onset_strength(const Spectrogram& db, const OnsetOptions& o) {
  if (o.lag < 1 || o.max_size < 1 || o.hop < 1 || o.n_fft < 1)
    throw Error("onset_strength: lag, max_size, hop and n_fft must be at least 1, got " +
                std::to_string(o.lag) + ", " + std::to_string(o.max_size) + ", " +
                std::to_string(o.hop) + ", " + std::to_string(o.n_fft));
  const Eigen::Index frames = db.cols();
  const Eigen::Index bands = db.rows();
  std::vector<float> onset(static_cast<std::size_t>(frames), 0.0f);
  if (bands == 0) return onset;

  const Spectrogram filtered = o.max_size > 1 ? max_filter_bands(db, o.max_size) : Spectrogram();
  const Spectrogram& ref = o.max_size > 1 ? filtered : db;
  const Eigen::Index shift = o.lag + (o.center ? o.n_fft / (2 * o.hop) : 0);
  std::vector<float> rise(static_cast<std::size_t>(bands));
  // Envelope value j compares frame j + lag with reference frame j and lands at j + shift.
  for (Eigen::Index j = 0; j + o.lag < frames && j + shift < frames; ++j) {
    const float* now = db.col(j + o.lag).data();
    const float* before = ref.col(j).data();
    for (Eigen::Index f = 0; f < bands; ++f) rise[f] = std::max(0.0f, now[f] - before[f]);
    float value;
    if (o.aggregate == OnsetAggregate::Median) {
      value = median(rise);
    } else {
      float sum = 0.0f;  // np.mean over axis 0: rows added in order, from 0
      for (Eigen::Index f = 0; f < bands; ++f) sum += rise[f];
      value = sum / static_cast<float>(bands);
    }
    onset[j + shift] = value;
  }
  return onset;
}

}  // namespace dancepro::audio
