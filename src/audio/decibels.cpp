#include "dancepro/audio/decibels.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {

Spectrogram power_to_db(const Spectrogram& power, double ref, double amin,
                        std::optional<double> top_db) {
  if (!(amin > 0)) throw Error("power_to_db: amin must be positive, got " + std::to_string(amin));
  if (top_db && *top_db < 0)
    throw Error("power_to_db: top_db must be non-negative, got " + std::to_string(*top_db));
  // numpy 1.24 with a float32 array and Python-float parameters: amin and the reference term
  // are rounded to float32, the values are float32; only the floor's max − top_db is float64.
  // numpy's 10·log10 is float32 (log10f, then × 10 rounded); here it is 10/ln 10 · ln x in
  // float64, rounded once — within an ulp of numpy's (4e-6 dB at 40 dB) and twice as fast as
  // glibc's log10f, which matters at 80 values per frame.
  constexpr double kTenOverLn10 = 4.3429448190325182765;  // 10 / ln 10
  const float floor_power = static_cast<float>(amin);
  const float ref_db = static_cast<float>(10.0 * std::log10(std::max(amin, std::abs(ref))));
  Spectrogram db(power.rows(), power.cols());
  const float* in = power.data();
  float* out = db.data();
  const Eigen::Index n = power.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double value = std::max(floor_power, in[i]);
    out[i] = static_cast<float>(kTenOverLn10 * std::log(value)) - ref_db;
  }
  if (top_db && n > 0) {
    const float floor_db = static_cast<float>(static_cast<double>(db.maxCoeff()) - *top_db);
    for (Eigen::Index i = 0; i < n; ++i) out[i] = std::max(out[i], floor_db);
  }
  return db;
}

Spectrogram amplitude_to_db(const Spectrogram& amplitude, double ref, double amin,
                            std::optional<double> top_db) {
  if (!(amin > 0)) throw Error("amplitude_to_db: amin must be positive, got " + std::to_string(amin));
  const Spectrogram power = amplitude.array().abs().square().matrix();  // np.square in float32
  return power_to_db(power, ref * ref, amin * amin, top_db);
}

}  // namespace dancepro::audio
