// The tensors of the training cache (cache.hpp), declared once: name, dtype and shape rule of
// each. The writer makes every tensor through this table and the reader checks every tensor
// against it, so a name, a dtype or a row shape cannot differ between the two.
#pragma once

#include <torch/torch.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dancepro/data/amateur_recipe.hpp"
#include "dancepro/data/dance_set.hpp"
#include "dancepro/nn/safetensors.hpp"

namespace dancepro::data::cache_format {

// What a tensor's rows count: it has one row per …
enum class Rows {
  ProfessionalFrames,  // … frame of the professional dances, concatenated in index order
  Professionals,       // … professional dance
  SongFrames,          // … frame of the songs
  Songs,               // … song
  CopyFrames,          // … frame of the stored copies (each its professional's length)
  Copies,              // … amateur copy
  KeyPoints,           // … key point of the copies' recipes
};

// Its element type: fixed, or the octahedral codes' (int8 for direction_bits ≤ 8, else int16).
enum class Dtype { DirectionCodes, Float16, Float32, Float64, Int32, UInt8 };

// Which caches hold it: all, those whose copies are stored, or those whose copies are recipes.
enum class Holder { Every, StoredCopies, RecipeCopies };

// The cache's tensors, by the index the writer and the reader use.
enum class Tensor {
  ProfessionalDirections,
  ProfessionalRootStart,
  ProfessionalRootSteps,
  ProfessionalBoneLengths,
  SongFeatures,
  SongRange,
  StoredDirections,
  StoredRootStart,
  StoredRootSteps,
  StoredGtIndex,
  RecipeKeys,
  RecipeShiftedKeys,
  RecipeWeights,
  RecipePull,
};
inline constexpr int kTensorCount = static_cast<int>(Tensor::RecipePull) + 1;

struct TensorSpec {
  Tensor tensor;  // its index in kTensors
  const char* name;
  Holder holder;
  Dtype dtype;
  Rows rows;
  int row_rank;                          // 0: one value per row
  std::array<std::int64_t, 2> row_shape;  // the first row_rank entries
};

// clang-format off
inline constexpr std::array<TensorSpec, kTensorCount> kTensors = {{
  // Directions as 2 octahedral codes per bone; roots as a float32 start + float16 steps.
  {Tensor::ProfessionalDirections,   "professional.directions",    Holder::Every,         Dtype::DirectionCodes,  Rows::ProfessionalFrames,  2,  {kBoneCount, 2}},
  {Tensor::ProfessionalRootStart,    "professional.root_start",    Holder::Every,         Dtype::Float32,         Rows::Professionals,       1,  {3, 0}},
  {Tensor::ProfessionalRootSteps,    "professional.root_steps",    Holder::Every,         Dtype::Float16,         Rows::ProfessionalFrames,  1,  {3, 0}},
  {Tensor::ProfessionalBoneLengths,  "professional.bone_lengths",  Holder::Every,         Dtype::Float32,         Rows::Professionals,       1,  {kBoneCount, 0}},
  // Songs as uint8 levels of an affine range (low, high) per song.
  {Tensor::SongFeatures,             "song.features",              Holder::Every,         Dtype::UInt8,           Rows::SongFrames,          1,  {kMelBands, 0}},
  {Tensor::SongRange,                "song.range",                 Holder::Every,         Dtype::Float32,         Rows::Songs,               1,  {2, 0}},
  {Tensor::StoredDirections,         "stored.directions",          Holder::StoredCopies,  Dtype::DirectionCodes,  Rows::CopyFrames,          2,  {kBoneCount, 2}},
  {Tensor::StoredRootStart,          "stored.root_start",          Holder::StoredCopies,  Dtype::Float32,         Rows::Copies,              1,  {3, 0}},
  {Tensor::StoredRootSteps,          "stored.root_steps",          Holder::StoredCopies,  Dtype::Float16,         Rows::CopyFrames,          1,  {3, 0}},
  {Tensor::StoredGtIndex,            "stored.gt_index",            Holder::StoredCopies,  Dtype::Float64,         Rows::CopyFrames,          0,  {0, 0}},
  {Tensor::RecipeKeys,               "recipe.keys",                Holder::RecipeCopies,  Dtype::Int32,           Rows::KeyPoints,           0,  {0, 0}},
  {Tensor::RecipeShiftedKeys,        "recipe.shifted_keys",        Holder::RecipeCopies,  Dtype::Float64,         Rows::KeyPoints,           0,  {0, 0}},
  {Tensor::RecipeWeights,            "recipe.weights",             Holder::RecipeCopies,  Dtype::Float32,         Rows::KeyPoints,           1,  {kRecipeBones, 0}},
  {Tensor::RecipePull,               "recipe.pull",                Holder::RecipeCopies,  Dtype::Float32,         Rows::Copies,              2,  {kRecipeBones, 3}},
}};
// clang-format on

// The row counts of one cache (from the set when writing, from the index when reading).
struct Counts {
  int direction_bits = 8;
  std::int64_t professional_frames = 0, professionals = 0, song_frames = 0, songs = 0;
  std::int64_t copy_frames = 0, copies = 0, key_points = 0;
};

torch::ScalarType dtype_of(const TensorSpec& spec, int direction_bits);
std::vector<std::int64_t> shape_of(const TensorSpec& spec, const Counts& counts);

// Adds `values` (whose dtype and shape must be the table's; a writer bug otherwise) as `tensor`.
void add_tensor(nn::TensorFile& file, Tensor tensor, const torch::Tensor& values, const Counts& counts);

// `tensor` of `file`, checked against the table. Throws dancepro::Error(origin, …) naming the
// tensor when the file lacks it or it has another dtype or shape.
const torch::Tensor& tensor_of(const nn::TensorFile& file, Tensor tensor, const Counts& counts,
                               const std::string& origin);

}  // namespace dancepro::data::cache_format
