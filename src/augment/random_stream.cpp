// MT19937 with numpy's double construction, and the per-copy seeds (splitmix64, FNV-1a).
#include "dancepro/augment/random_stream.hpp"

#include <cmath>

#include "dancepro/io/hashing.hpp"

namespace dancepro::augment {

UniformStream UniformStream::numpy_seeded(std::uint32_t seed) {
  return UniformStream(std::mt19937(seed));
}

UniformStream UniformStream::seeded(std::uint64_t seed) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed & 0xffffffffU),
                         static_cast<std::uint32_t>(seed >> 32)};
  return UniformStream(std::mt19937(sequence));
}

double UniformStream::uniform() {
  // numpy's mt19937_next_double (legacy random_sample).
  const std::uint32_t a = static_cast<std::uint32_t>(engine_()) >> 5;
  const std::uint32_t b = static_cast<std::uint32_t>(engine_()) >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

double UniformStream::uniform(double low, double high) { return low + (high - low) * uniform(); }

double UniformStream::tanh_draw(double alpha, double beta) {
  return alpha * std::tanh(uniform(-3.0, 3.0)) + beta;
}

std::uint64_t copy_seed(RngStream stream, std::uint64_t seed, std::string_view name,
                        int split_index, int copy) {
  if (stream == RngStream::Numpy)
    return (seed + 1000ULL * static_cast<std::uint64_t>(copy) +
            static_cast<std::uint64_t>(split_index)) & 0xffffffffULL;
  return io::derive_seed(seed, {io::fnv1a64(name), static_cast<std::uint64_t>(copy)});
}

UniformStream make_stream(RngStream stream, std::uint64_t seed) {
  return stream == RngStream::Numpy
             ? UniformStream::numpy_seeded(static_cast<std::uint32_t>(seed))
             : UniformStream::seeded(seed);
}

}  // namespace dancepro::augment
