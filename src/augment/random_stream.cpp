// MT19937 with numpy's double construction, and the per-copy seeds (splitmix64, FNV-1a).
#include "dancepro/augment/random_stream.hpp"

#include <cmath>

namespace dancepro::augment {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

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
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ fnv1a64(name));
  return splitmix64(h ^ static_cast<std::uint64_t>(copy));
}

UniformStream make_stream(RngStream stream, std::uint64_t seed) {
  return stream == RngStream::Numpy
             ? UniformStream::numpy_seeded(static_cast<std::uint32_t>(seed))
             : UniformStream::seeded(seed);
}

}  // namespace dancepro::augment
