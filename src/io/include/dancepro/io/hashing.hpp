// Fixed, platform-independent 64-bit mixes, so that seeds derived from them (augmentation
// copies, batch order, crops, the golden cost matrices) are the same on every machine and
// standard library.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace dancepro::io {

// The increment of splitmix64's state (Steele, Lea & Flood 2014).
inline constexpr std::uint64_t kSplitmixGamma = 0x9e3779b97f4a7c15ULL;

// splitmix64 as a hash: the generator's output for state x (x advanced by one gamma, then mixed).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += kSplitmixGamma;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A seed derived from `seed` and `parts` in order: splitmix64(…splitmix64(splitmix64(seed) ^ p₀)
// ^ p₁ …), so that every (seed, parts) names its own stream, the same everywhere.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = splitmix64(seed);
  for (const std::uint64_t part : parts) h = splitmix64(h ^ part);
  return h;
}

// FNV-1a, 64 bits: a name's hash.
constexpr std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace dancepro::io
