// The random draws of one amateur copy (DESIGN §5.3 steps 4 and 7).
//
// Every draw is the authors' `U_distribution`: alpha·tanh(U(−3, 3)) + beta. The uniform numbers
// come from MT19937 (std::mt19937, whose integer seeding is numpy's legacy `np.random.seed`) and
// become doubles exactly as numpy's `random_sample` makes them: from two successive 32-bit
// outputs a and b, ((a >> 5)·2^26 + (b >> 6)) / 2^53 ∈ [0, 1). With the authors' seed, the stream
// is theirs draw for draw. The order of draws within a copy is fixed by augment_dance: the
// joints × keys spatial values first (joint-major), then K − 2 shifts per attempt.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

#include "dancepro/augment/config.hpp"

namespace dancepro::augment {

class UniformStream {
 public:
  // `np.random.seed(seed)` (init_genrand).
  static UniformStream numpy_seeded(std::uint32_t seed);
  // All 64 bits of `seed`, through std::seed_seq{low 32 bits, high 32 bits} (the seed_seq
  // algorithm is fixed by the C++ standard, so the stream is the same on every platform).
  static UniformStream seeded(std::uint64_t seed);

  double uniform();                        // [0, 1), 53 random bits
  double uniform(double low, double high);  // low + (high − low)·uniform(), as numpy
  // The authors' U_distribution: alpha·tanh(U(−3, 3)) + beta.
  double tanh_draw(double alpha, double beta);

 private:
  explicit UniformStream(std::mt19937 engine) : engine_(engine) {}
  std::mt19937 engine_;
};

// The seed of amateur copy `copy` (1-based) of dance `name`, line `split_index` of its list:
//  RngStream::Dancepro: splitmix64(splitmix64(splitmix64(seed) ⊕ fnv1a64(name)) ⊕ copy), so a copy
//                       depends only on (seed, name, copy);
//  RngStream::Numpy:    (seed + 1000·copy + split_index) mod 2^32, the authors' val-set rule.
std::uint64_t copy_seed(RngStream stream, std::uint64_t seed, std::string_view name,
                        int split_index, int copy);
// The stream that `copy_seed` starts.
UniformStream make_stream(RngStream stream, std::uint64_t copy_seed);

}  // namespace dancepro::augment
