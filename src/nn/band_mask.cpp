#include "dancepro/nn/band_mask.hpp"

#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {
namespace {

// Floor and ceiling of a / b for b > 0 and any sign of a.
int floor_div(int a, int b) { return a / b - ((a % b != 0) && (a < 0)); }
int ceil_div(int a, int b) { return -floor_div(-a, b); }

}  // namespace

AttentionBand full_resolution_band(const AttentionConfig& config) {
  if (config.delta < 1) throw Error("model.attention.delta: must be at least 1");
  AttentionBand band;
  band.first_offset = config.band_symmetric ? -(config.delta - 1) : -config.delta;
  const int last = config.delta - 1;
  band.values.assign(static_cast<std::size_t>(last - band.first_offset + 1), 0.0f);
  band.beyond_value = config.mask_value;
  return band;
}

AttentionBand pooled_band(const AttentionBand& band, std::span<const int> strides) {
  // Work in double per level; every value is a multiple of mask_value / F and stays exact.
  int first = band.first_offset;
  std::vector<double> values(band.values.begin(), band.values.end());
  double beyond = band.beyond_value;
  for (int s : strides) {
    if (s < 1) throw Error("pooled_band: strides must be positive");
    if (s == 1) continue;
    const int last = first + static_cast<int>(values.size()) - 1;
    const auto old_value = [&](int offset) {
      return offset < first || offset > last ? beyond : values[static_cast<std::size_t>(offset - first)];
    };
    // Latent offset k covers the offsets s·k + b − a for a, b in [0, s).
    const int new_first = ceil_div(first - (s - 1), s);
    const int new_last = floor_div(last + (s - 1), s);
    std::vector<double> pooled;
    for (int k = new_first; k <= new_last; ++k) {
      double sum = 0.0;
      for (int a = 0; a < s; ++a)
        for (int b = 0; b < s; ++b) sum += old_value(s * k + b - a);
      pooled.push_back(sum / s);
    }
    first = new_first;
    values = std::move(pooled);
    beyond *= s;
  }
  AttentionBand out;
  out.first_offset = first;
  out.values.assign(values.begin(), values.end());
  out.beyond_value = beyond;
  return out;
}

}  // namespace dancepro::nn
