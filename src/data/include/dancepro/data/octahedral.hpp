// Unit 3-vectors as two small signed integers: the octahedral map (Meyer et al. 2010; the
// "precise oct" encoder of Cigolle et al., JCGT 3(2), 2014). The sphere is projected onto the
// octahedron |x| + |y| + |z| = 1, the lower half is folded over the upper one, and the square
// that results is quantised to `bits`-bit signed normalised integers per axis.
//
// It is how the training cache stores bone directions (DESIGN §3.2): 2 × int8 per bone instead of
// 3 × fp16. The encoder is exhaustive over the four neighbouring grid points, so the angular error
// is the grid's best, not the rounding's: measured over 10^6 random directions, max 0.50° and
// mean 0.20° at 8 bits, max 0.0019° at 16 bits (tests/data/octahedral_test.cpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace dancepro::data {

// Octahedral coordinates of a direction: each in [−(2^(bits−1) − 1), 2^(bits−1) − 1].
using OctahedralCode = std::array<std::int16_t, 2>;

inline constexpr int kMinOctahedralBits = 4;
inline constexpr int kMaxOctahedralBits = 16;

// `direction` need not be unit length but must be non-zero and finite (a zero vector encodes as
// +z). `bits` in [4, 16]; anything else is a programming error (asserted).
OctahedralCode encode_octahedral(const Eigen::Vector3f& direction, int bits);

// The unit vector a code stands for.
Eigen::Vector3f decode_octahedral(OctahedralCode code, int bits);

}  // namespace dancepro::data
