#include "dancepro/audio/numpy_sum.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dancepro::audio {
namespace {

// numpy's pairwise_sum (numpy/core/src/umath/loops_utils.h.src), for float32, block size 128.
float pairwise(const float* a, std::size_t n) {
  if (n < 8) {
    float sum = 0.0f;
    for (std::size_t i = 0; i < n; ++i) sum += a[i];
    return sum;
  }
  if (n <= 128) {
    float r[8];
    for (int j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - n % 8; i += 8)
      for (int j = 0; j < 8; ++j) r[j] += a[i + j];
    float sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) sum += a[i];
    return sum;
  }
  std::size_t half = n / 2;
  half -= half % 8;
  return pairwise(a, half) + pairwise(a + half, n - half);
}

}  // namespace

// numpy's reduction runs through its iterator's buffer of 8192 elements: the accumulator starts
// at add's identity 0 and adds the pairwise sum of each 8192-element chunk in turn.
float pairwise_sum(std::span<const float> values) {
  constexpr std::size_t kChunk = 8192;
  float sum = 0.0f;
  for (std::size_t i = 0; i < values.size(); i += kChunk)
    sum += pairwise(values.data() + i, std::min(kChunk, values.size() - i));
  return sum;
}

float numpy_mean(std::span<const float> values) {
  return pairwise_sum(values) / static_cast<float>(values.size());
}

float numpy_std(std::span<const float> values, int ddof) {
  const float mean = numpy_mean(values);
  std::vector<float> squares(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float d = values[i] - mean;
    squares[i] = d * d;
  }
  const auto count = static_cast<std::int64_t>(values.size()) - ddof;
  return std::sqrt(pairwise_sum(squares) / static_cast<float>(count > 0 ? count : 0));
}

}  // namespace dancepro::audio
