// Small, smooth, made-up dances for the data and train tests: they exercise the shapes and the
// arithmetic without the cost of reading BVH files. The real-data tests use ../shared.
#pragma once

#include <cstdint>

#include "dancepro/data/dance_set.hpp"

namespace dancepro::data::synthetic {

// A professional dance of `frames` frames whose bone directions turn smoothly (unit vectors,
// different per `seed`), with a wandering root and the AIST++ bone lengths.
ProfessionalDance professional_dance(const std::string& name, int frames, std::uint32_t seed);

// A recipe for a dance of `frames` frames: keys every ~180 frames, shifts of up to ±40 frames
// (less on short dances, so keys never cross),
// weights in [0.3, 2.3], limb/spine pulls as dancepro's augmentation has them.
AmateurRecipe recipe(int frames, std::uint32_t seed);

// Song features of `frames` frames in a dB-like range.
SongFeatures music(const std::string& song, int frames, std::uint32_t seed);

// `dances` professionals of the given lengths on songs "mA0", "mB1", …, each with `copies`
// amateur copies made from synthetic recipes (directions filled in, recipe kept).
DanceSet dance_set(const std::vector<int>& lengths, int copies, std::uint32_t seed);

}  // namespace dancepro::data::synthetic
