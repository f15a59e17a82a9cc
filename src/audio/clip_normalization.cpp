#include "dancepro/audio/clip_normalization.hpp"

#include "dancepro/audio/numpy_sum.hpp"

namespace dancepro::audio {

Spectrogram normalize_clip(const Spectrogram& db) {
  if (db.size() == 0) return db;
  // np.mean(db) runs over librosa's array in memory order: band-major, i.e. our transpose.
  const Spectrogram band_major = db.transpose();
  const float mean = numpy_mean({band_major.data(), static_cast<std::size_t>(band_major.size())});
  const float max = db.maxCoeff();
  const float min = db.minCoeff();
  if (!(max > min)) return Spectrogram::Zero(db.rows(), db.cols());
  const float range = max - min;
  return ((db.array() - mean) / range).matrix();
}

}  // namespace dancepro::audio
