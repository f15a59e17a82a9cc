#include "dancepro/data/cache.hpp"

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/octahedral.hpp"
#include "dancepro/io/config.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "cache_tensors.hpp"

namespace dancepro::data {
namespace {

constexpr const char* kSchema = "dancepro-training-cache";
constexpr const char* kVersion = "1";

using Json = nlohmann::json;
using cache_format::Counts;
using cache_format::Tensor;

// ---- writing ------------------------------------------------------------------------------

torch::Tensor octahedral_codes(std::span<const float> directions, int bits) {
  const std::int64_t vectors = static_cast<std::int64_t>(directions.size()) / 3;
  auto codes = torch::empty({vectors / kBoneCount, kBoneCount, 2}, torch::kInt16);
  auto* out = codes.data_ptr<std::int16_t>();
  for (std::int64_t v = 0; v < vectors; ++v) {
    const auto code = encode_octahedral(Eigen::Map<const Eigen::Vector3f>(&directions[3 * v]), bits);
    out[2 * v] = code[0];
    out[2 * v + 1] = code[1];
  }
  return bits <= 8 ? codes.to(torch::kInt8) : codes;
}

// The root track as its first position and per-frame steps in float16. Each step is taken from
// the position the reader will have reconstructed so far (error feedback), so the float16
// rounding does not accumulate along the dance: every reconstructed position is within half a
// float16 step-rounding of the original.
void append_root_track(std::span<const float> root, std::vector<float>& starts,
                       std::vector<at::Half>& steps) {
  const std::size_t frames = root.size() / 3;
  for (int axis = 0; axis < 3; ++axis) starts.push_back(root[axis]);
  double reconstructed[3] = {root[0], root[1], root[2]};
  for (std::size_t t = 0; t < frames; ++t) {
    for (int axis = 0; axis < 3; ++axis) {
      const at::Half step = t == 0 ? at::Half(0.0f)
                                   : at::Half(static_cast<float>(root[3 * t + axis] -
                                                                 reconstructed[axis]));
      if (t > 0) reconstructed[axis] += static_cast<float>(step);
      steps.push_back(step);
    }
  }
}

// `values` as tensor `tensor` of the cache, in the table's shape (cache_tensors.hpp).
template <class T>
void add_values(nn::TensorFile& file, Tensor tensor, const std::vector<T>& values, const Counts& counts) {
  const auto& spec = cache_format::kTensors[static_cast<std::size_t>(tensor)];
  const std::vector<std::int64_t> shape = cache_format::shape_of(spec, counts);
  std::int64_t size = 1;
  for (const std::int64_t n : shape) size *= n;
  if (size != static_cast<std::int64_t>(values.size()))
    throw std::logic_error(std::string("write_cache: ") + std::to_string(values.size()) + " values for tensor '" +
                           spec.name + "' of " + std::to_string(size));
  const auto type = c10::CppTypeToScalarType<T>::value;
  const torch::Tensor t = torch::from_blob(const_cast<T*>(values.data()), shape, torch::TensorOptions(type)).clone();
  cache_format::add_tensor(file, tensor, t, counts);
}

struct QuantisedSong {
  float low = 0, high = 0;
};

QuantisedSong quantise_song(const SongFeatures& song, std::vector<std::uint8_t>& out) {
  QuantisedSong q;
  if (song.values.empty()) return q;
  const auto [lo, hi] = std::minmax_element(song.values.begin(), song.values.end());
  q.low = *lo;
  q.high = *hi;
  const float range = q.high - q.low;
  for (const float v : song.values) {
    const float level = range > 0 ? std::round((v - q.low) / range * 255.0f) : 0.0f;
    out.push_back(static_cast<std::uint8_t>(std::clamp(level, 0.0f, 255.0f)));
  }
  return q;
}

void check_set(const DanceSet& set, const CacheOptions& options) {
  if (options.direction_bits < kMinOctahedralBits || options.direction_bits > kMaxOctahedralBits)
    throw Error("cache: direction_bits must lie in [4, 16], got " +
                std::to_string(options.direction_bits));
  for (const auto& p : set.professionals) {
    const auto frames = static_cast<std::size_t>(p.frames);
    if (p.frames < 1 || p.directions.size() != frames * kDirectionChannels ||
        p.root_positions.size() != frames * 3)
      throw Error("cache: professional dance '" + p.name + "' has arrays of the wrong size");
    if (set.find_song(p.song) < 0)
      throw Error("cache: professional dance '" + p.name + "' has no song '" + p.song + "'");
  }
  for (const auto& s : set.songs)
    if (s.values.size() != static_cast<std::size_t>(s.frames) * kMelBands)
      throw Error("cache: song '" + s.song + "' has a feature matrix of the wrong size");
  for (const auto& a : set.amateurs) {
    if (a.professional < 0 || a.professional >= static_cast<int>(set.professionals.size()))
      throw Error("cache: amateur copy '" + a.name + "' has no professional dance");
    const auto frames = static_cast<std::size_t>(set.professionals[a.professional].frames);
    if (options.amateurs == AmateurStorage::Recipes) {
      if (!a.recipe) throw Error("cache: amateur copy '" + a.name + "' has no recipe to store");
      validate_recipe(*a.recipe, static_cast<int>(frames));
    } else if (a.directions.size() != frames * kDirectionChannels ||
               a.root_positions.size() != frames * 3 || a.gt_index.size() != frames) {
      throw Error("cache: amateur copy '" + a.name + "' has no directions, root or gt_index of " +
                  std::to_string(frames) + " frames to store");
    }
  }
}

// ---- reading ------------------------------------------------------------------------------

std::vector<float> decode_directions(const torch::Tensor& codes, std::int64_t first,
                                     std::int64_t frames, int bits) {
  const torch::Tensor rows = codes.narrow(0, first, frames).to(torch::kInt16).contiguous();
  const auto* in = rows.data_ptr<std::int16_t>();
  std::vector<float> out(static_cast<std::size_t>(frames) * kDirectionChannels);
  for (std::int64_t v = 0; v < frames * kBoneCount; ++v) {
    const Eigen::Vector3f d = decode_octahedral({in[2 * v], in[2 * v + 1]}, bits);
    std::copy(d.data(), d.data() + 3, &out[3 * v]);
  }
  return out;
}

std::vector<float> decode_root(const torch::Tensor& starts, std::int64_t item,
                               const torch::Tensor& steps, std::int64_t first,
                               std::int64_t frames) {
  const auto start = starts[item].contiguous();
  const torch::Tensor rows = steps.narrow(0, first, frames).to(torch::kFloat32).contiguous();
  const float* s = rows.data_ptr<float>();
  std::vector<float> out(static_cast<std::size_t>(frames) * 3);
  double position[3];
  for (int axis = 0; axis < 3; ++axis) position[axis] = start[axis].item<float>();
  for (std::int64_t t = 0; t < frames; ++t) {
    for (int axis = 0; axis < 3; ++axis) {
      if (t > 0) position[axis] += s[3 * t + axis];
      out[3 * t + axis] = static_cast<float>(position[axis]);
    }
  }
  return out;
}

template <class T>
std::vector<T> values_of(const torch::Tensor& t, std::int64_t first, std::int64_t count) {
  const torch::Tensor rows = t.narrow(0, first, count).contiguous();
  const T* p = rows.data_ptr<T>();
  return std::vector<T>(p, p + rows.numel());
}

std::string preset_yaml(audio::FeaturePreset preset) {
  return io::dump_config(audio::feature_preset_schema(preset), /*with_comments=*/false);
}

AmateurCopy copy_named(const Json& entry) {
  AmateurCopy copy;
  copy.name = entry.at("name").get<std::string>();
  copy.professional = entry.at("professional").get<int>();
  copy.copy = entry.at("copy").get<int>();
  return copy;
}

Json index_of(const nn::TensorFile& file, const std::string& origin) {
  const auto field = [&](const std::string& key) -> const std::string& {
    const auto it = file.metadata.find(key);
    if (it == file.metadata.end()) throw Error(origin, "not a training cache (no '" + key + "')");
    return it->second;
  };
  if (field("schema") != kSchema) throw Error(origin, "not a training cache (schema '" + field("schema") + "')");
  if (field("version") != kVersion)
    throw Error(origin, "training cache version " + field("version") + " is not supported (this build reads " + kVersion + ")");
  try {
    return Json::parse(field("index"));
  } catch (const Json::exception& e) {
    throw Error(origin, std::string("training cache index: ") + e.what());
  }
}

// The row counts of a cache read back, from its index; copies name their professional by index.
Counts counts_of(const Json& index, const std::string& origin) {
  Counts c;
  c.direction_bits = index.at("direction_bits").get<int>();
  if (c.direction_bits < kMinOctahedralBits || c.direction_bits > kMaxOctahedralBits)
    throw Error(origin, "training cache: direction_bits " + std::to_string(c.direction_bits) + " out of range");
  std::vector<int> frames;
  for (const auto& p : index.at("professionals")) {
    frames.push_back(p.at("frames").get<int>());
    c.professional_frames += frames.back();
  }
  c.professionals = static_cast<std::int64_t>(frames.size());
  for (const auto& s : index.at("songs")) c.song_frames += s.at("frames").get<int>();
  c.songs = static_cast<std::int64_t>(index.at("songs").size());
  const bool recipes = index.at("amateur_storage").get<std::string>() == "recipes";
  for (const auto& a : index.at("amateurs")) {
    const int p = a.at("professional").get<int>();
    if (p < 0 || p >= static_cast<int>(frames.size()))
      throw Error(origin, "training cache: copy '" + a.at("name").get<std::string>() + "' names no professional dance");
    if (recipes)
      c.key_points += a.at("keys").get<int>();
    else
      c.copy_frames += frames[static_cast<std::size_t>(p)];
  }
  c.copies = static_cast<std::int64_t>(index.at("amateurs").size());
  return c;
}

// A tensor that no cache of this storage holds is refused: the table is the whole format.
void refuse_unknown_tensors(const nn::TensorFile& file, cache_format::Holder copies, const std::string& origin) {
  for (const auto& [name, tensor] : file.tensors) {
    const bool known = std::any_of(cache_format::kTensors.begin(), cache_format::kTensors.end(), [&](const auto& spec) {
      return name == spec.name && (spec.holder == cache_format::Holder::Every || spec.holder == copies);
    });
    if (!known) throw Error(origin, "training cache holds an unexpected tensor '" + name + "'");
  }
}

}  // namespace

void write_cache(const std::filesystem::path& path, const DanceSet& set,
                 const CacheOptions& options) {
  check_set(set, options);
  const int bits = options.direction_bits;
  Json index = {{"direction_bits", bits},
                {"music_preset", preset_yaml(set.music_preset)},
                {"amateur_storage",
                 options.amateurs == AmateurStorage::Recipes ? "recipes" : "directions"}};
  Counts counts;
  counts.direction_bits = bits;
  counts.professionals = static_cast<std::int64_t>(set.professionals.size());
  for (const auto& p : set.professionals) counts.professional_frames += p.frames;
  counts.songs = static_cast<std::int64_t>(set.songs.size());
  for (const auto& s : set.songs) counts.song_frames += s.frames;
  counts.copies = static_cast<std::int64_t>(set.amateurs.size());
  for (const auto& a : set.amateurs) {
    if (options.amateurs == AmateurStorage::Recipes)
      counts.key_points += static_cast<std::int64_t>(a.recipe->keys.size());
    else
      counts.copy_frames += set.professionals[a.professional].frames;
  }
  nn::TensorFile file;

  std::vector<float> directions, root_starts, lengths;
  std::vector<at::Half> root_steps;
  for (const auto& p : set.professionals) {
    index["professionals"].push_back({{"name", p.name}, {"song", p.song}, {"frames", p.frames}});
    directions.insert(directions.end(), p.directions.begin(), p.directions.end());
    append_root_track(p.root_positions, root_starts, root_steps);
    lengths.insert(lengths.end(), p.bone_lengths.begin(), p.bone_lengths.end());
  }
  cache_format::add_tensor(file, Tensor::ProfessionalDirections, octahedral_codes(directions, bits), counts);
  add_values(file, Tensor::ProfessionalRootStart, root_starts, counts);
  add_values(file, Tensor::ProfessionalRootSteps, root_steps, counts);
  add_values(file, Tensor::ProfessionalBoneLengths, lengths, counts);

  std::vector<std::uint8_t> levels;
  std::vector<float> ranges;
  for (const auto& s : set.songs) {
    const QuantisedSong q = quantise_song(s, levels);
    ranges.insert(ranges.end(), {q.low, q.high});
    index["songs"].push_back({{"song", s.song}, {"frames", s.frames}});
  }
  add_values(file, Tensor::SongFeatures, levels, counts);
  add_values(file, Tensor::SongRange, ranges, counts);

  index["amateurs"] = Json::array();
  if (options.amateurs == AmateurStorage::Directions) {
    std::vector<float> am_directions, am_starts;
    std::vector<at::Half> am_steps;
    std::vector<double> gt;
    for (const auto& a : set.amateurs) {
      index["amateurs"].push_back({{"name", a.name}, {"professional", a.professional}, {"copy", a.copy}});
      am_directions.insert(am_directions.end(), a.directions.begin(), a.directions.end());
      append_root_track(a.root_positions, am_starts, am_steps);
      gt.insert(gt.end(), a.gt_index.begin(), a.gt_index.end());
    }
    cache_format::add_tensor(file, Tensor::StoredDirections, octahedral_codes(am_directions, bits), counts);
    add_values(file, Tensor::StoredRootStart, am_starts, counts);
    add_values(file, Tensor::StoredRootSteps, am_steps, counts);
    add_values(file, Tensor::StoredGtIndex, gt, counts);
  } else {
    std::vector<std::int32_t> keys;
    std::vector<double> shifted;
    std::vector<float> weights, pulls;
    for (const auto& a : set.amateurs) {
      const AmateurRecipe& r = *a.recipe;
      index["amateurs"].push_back({{"name", a.name}, {"professional", a.professional}, {"copy", a.copy}, {"keys", r.keys.size()}});
      keys.insert(keys.end(), r.keys.begin(), r.keys.end());
      shifted.insert(shifted.end(), r.shifted_keys.begin(), r.shifted_keys.end());
      weights.insert(weights.end(), r.weights.begin(), r.weights.end());
      for (const auto& u : r.pull) pulls.insert(pulls.end(), u.begin(), u.end());
    }
    add_values(file, Tensor::RecipeKeys, keys, counts);
    add_values(file, Tensor::RecipeShiftedKeys, shifted, counts);
    add_values(file, Tensor::RecipeWeights, weights, counts);
    add_values(file, Tensor::RecipePull, pulls, counts);
  }

  file.metadata = {{"schema", kSchema},
                   {"version", kVersion},
                   {"description", options.description},
                   {"index", index.dump()}};
  nn::write_tensor_file(path, file);
}

DanceSet read_cache(const std::filesystem::path& path) {
  const std::string origin = path.string();
  const nn::TensorFile file = nn::read_tensor_file(path);
  const Json index = index_of(file, origin);
  DanceSet set;
  try {
    const Counts counts = counts_of(index, origin);
    const auto tensor = [&](Tensor t) -> const torch::Tensor& { return cache_format::tensor_of(file, t, counts, origin); };
    const int bits = counts.direction_bits;
    io::apply_config_text(audio::feature_preset_schema(set.music_preset),
                          index.at("music_preset").get<std::string>(), origin + " (music preset)");
    const std::string storage = index.at("amateur_storage").get<std::string>();
    if (storage != "directions" && storage != "recipes")
      throw Error(origin, "training cache: unknown amateur storage '" + storage + "'");
    refuse_unknown_tensors(file, storage == "recipes" ? cache_format::Holder::RecipeCopies : cache_format::Holder::StoredCopies, origin);

    const auto& codes = tensor(Tensor::ProfessionalDirections);
    const auto& starts = tensor(Tensor::ProfessionalRootStart);
    const auto& steps = tensor(Tensor::ProfessionalRootSteps);
    const auto& lengths = tensor(Tensor::ProfessionalBoneLengths);
    std::int64_t first = 0;
    for (const auto& p : index.at("professionals")) {
      ProfessionalDance dance;
      dance.name = p.at("name").get<std::string>();
      dance.song = p.at("song").get<std::string>();
      dance.frames = p.at("frames").get<int>();
      const auto item = static_cast<std::int64_t>(set.professionals.size());
      dance.directions = decode_directions(codes, first, dance.frames, bits);
      dance.root_positions = decode_root(starts, item, steps, first, dance.frames);
      const auto l = values_of<float>(lengths, item, 1);
      std::copy(l.begin(), l.end(), dance.bone_lengths.begin());
      first += dance.frames;
      set.professionals.push_back(std::move(dance));
    }

    const auto& levels = tensor(Tensor::SongFeatures);
    const auto& ranges = tensor(Tensor::SongRange);
    first = 0;
    for (const auto& s : index.at("songs")) {
      SongFeatures song;
      song.song = s.at("song").get<std::string>();
      song.frames = s.at("frames").get<int>();
      const auto q = values_of<std::uint8_t>(levels, first, song.frames);
      const auto range = values_of<float>(ranges, static_cast<std::int64_t>(set.songs.size()), 1);
      song.values.resize(q.size());
      for (std::size_t i = 0; i < q.size(); ++i)
        song.values[i] = range[0] + static_cast<float>(q[i]) * (range[1] - range[0]) / 255.0f;
      first += song.frames;
      set.songs.push_back(std::move(song));
    }

    const auto& amateurs = index.at("amateurs");
    const auto frames_of = [&](const Json& a) { return set.professionals[a.at("professional").get<std::size_t>()].frames; };
    if (storage == "directions") {
      const auto& am_codes = tensor(Tensor::StoredDirections);
      const auto& am_starts = tensor(Tensor::StoredRootStart);
      const auto& am_steps = tensor(Tensor::StoredRootSteps);
      const auto& gt = tensor(Tensor::StoredGtIndex);
      first = 0;
      for (const auto& a : amateurs) {
        AmateurCopy copy = copy_named(a);
        const int n = frames_of(a);
        const auto item = static_cast<std::int64_t>(set.amateurs.size());
        copy.directions = decode_directions(am_codes, first, n, bits);
        copy.root_positions = decode_root(am_starts, item, am_steps, first, n);
        copy.gt_index = values_of<double>(gt, first, n);
        first += n;
        set.amateurs.push_back(std::move(copy));
      }
    } else {
      const auto& keys = tensor(Tensor::RecipeKeys);
      const auto& shifted = tensor(Tensor::RecipeShiftedKeys);
      const auto& weights = tensor(Tensor::RecipeWeights);
      const auto& pulls = tensor(Tensor::RecipePull);
      first = 0;
      for (const auto& a : amateurs) {
        AmateurCopy copy = copy_named(a);
        const int k = a.at("keys").get<int>();
        AmateurRecipe recipe;
        recipe.keys = values_of<std::int32_t>(keys, first, k);
        recipe.shifted_keys = values_of<double>(shifted, first, k);
        recipe.weights = values_of<float>(weights, first, k);
        const auto u = values_of<float>(pulls, static_cast<std::int64_t>(set.amateurs.size()), 1);
        for (int b = 0; b < kRecipeBones; ++b)
          std::copy(&u[3 * b], &u[3 * b + 3], recipe.pull[b].begin());
        validate_recipe(recipe, frames_of(a));
        copy.gt_index = gt_index_of(recipe, frames_of(a));
        copy.recipe = std::move(recipe);
        first += k;
        set.amateurs.push_back(std::move(copy));
      }
    }
  } catch (const Json::exception& e) {
    throw Error(origin, std::string("training cache index: ") + e.what());
  }
  return set;
}

CacheSummary summarise_cache(const std::filesystem::path& path) {
  const std::string origin = path.string();
  const nn::TensorFile file = nn::read_tensor_file(path);
  const Json index = index_of(file, origin);
  CacheSummary summary;
  if (const auto it = file.metadata.find("description"); it != file.metadata.end())
    summary.description = it->second;
  try {
    audio::FeaturePreset preset;
    io::apply_config_text(audio::feature_preset_schema(preset),
                          index.at("music_preset").get<std::string>(), origin + " (music preset)");
    summary.music_preset = preset.name;
    summary.direction_bits = index.at("direction_bits").get<int>();
    std::vector<int> frames;
    for (const auto& p : index.at("professionals")) {
      frames.push_back(p.at("frames").get<int>());
      summary.professional_frames += frames.back();
    }
    for (const auto& a : index.at("amateurs")) {
      const int p = a.at("professional").get<int>();
      if (p >= 0 && p < static_cast<int>(frames.size())) summary.amateur_frames += frames[p];
    }
    summary.professionals = static_cast<int>(frames.size());
    summary.songs = static_cast<int>(index.at("songs").size());
    summary.amateurs = static_cast<int>(index.at("amateurs").size());
  } catch (const Json::exception& e) {
    throw Error(origin, std::string("training cache index: ") + e.what());
  }
  return summary;
}

}  // namespace dancepro::data
