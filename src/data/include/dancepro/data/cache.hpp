// The training cache: a DanceSet in one compact safetensors file (nn/safetensors.hpp), small
// enough that the whole train split travels to the GPU machine in one call (≤ 64 MiB, DESIGN
// §3.2, §8), and readable from Python with the `safetensors` package.
//
// What it holds, and at what precision (numbers for the 980 train dances, 837,814 frames):
//   professional directions  octahedral codes, 2 × int8 per bone (`direction_bits` 8) or
//                            2 × int16 (9–16)                             33.5 MB at 8 bits
//   professional root track  first position (float32) + per-frame steps (float16): the MotionEnc
//                            features only use its differences              5.0 MB
//   bone lengths             float32, 20 per dance
//   song features            uint8, affine per song (`low` + q·(`high` − `low`)/255), the
//                            song-level matrices of song_features.hpp       8.8 MB (exact preset)
//   amateur copies           either stored (directions, root and gt_index as above, gt_index
//                            float64) or as their recipes (amateur_recipe.hpp: keys int32,
//                            shifted keys float64, weights float32, pulls float32), ≈ 1.4 MB for
//                            the 3,920 train copies, made again by prepare_training_set.
// Measured costs of the quantisation are in docs/training.md (8-bit directions: 0.030 units of
// PoseError on the professional val dances; 16-bit: 0.0001).
//
// Layout: tensors `professional.*`, `song.*`, `stored.*`, `recipe.*`, concatenated over items in
// index order; metadata `schema` = "dancepro-training-cache", `version` = "1", and `index`, a
// JSON document naming every item with its frame range. Written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "dancepro/data/dance_set.hpp"

namespace dancepro::data {

enum class AmateurStorage {
  Directions,  // every copy's directions and root (it must have them)
  Recipes,     // every copy's recipe (it must have one); the copies are re-made on load
};

struct CacheOptions {
  int direction_bits = 8;  // octahedral bits per axis, 4…16; ≤ 8 is stored as int8
  AmateurStorage amateurs = AmateurStorage::Directions;
  std::string description;  // free text kept in the metadata (what the set was made from)
};

// Throws dancepro::Error for inconsistent sets (array sizes that disagree with `frames`, a copy
// that lacks what `options.amateurs` stores, an unknown song or professional index) and on
// write failure.
void write_cache(const std::filesystem::path& path, const DanceSet& set,
                 const CacheOptions& options = {});

// Reads a cache back. Copies stored as recipes come back with their recipe and gt_index but no
// directions yet (make_missing_amateurs, or prepare_training_set, makes them). Throws
// dancepro::Error for a file that is not a training cache of a known version or whose tensors
// disagree with its index.
DanceSet read_cache(const std::filesystem::path& path);

// What a cache holds, from its index (for `make-cache --info` and the training log).
struct CacheSummary {
  std::string description;
  std::string music_preset;  // the preset's name
  int direction_bits = 0;
  int professionals = 0, songs = 0, amateurs = 0;
  std::int64_t professional_frames = 0, amateur_frames = 0;
};
CacheSummary summarise_cache(const std::filesystem::path& path);

}  // namespace dancepro::data
