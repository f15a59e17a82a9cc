#include "synthetic_dances.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/data/amateur_resynthesis.hpp"

namespace dancepro::data::synthetic {
namespace {

// DESIGN §5.1 table, bones 1…20.
constexpr std::array<float, kBoneCount> kAistppBoneLengths = {
    2.2819f, 6.3958f, 7.3389f, 2.0230f, 2.2819f, 6.3958f, 7.3389f, 2.0230f, 1.9633f, 1.9509f,
    1.6357f, 1.6842f, 3.1977f, 5.45f,   3.45f,   0.75f,   3.1977f, 5.45f,   3.45f,   0.75f};

// Bones blended toward −y (limbs) and +y (spine) by dancepro's augmentation, by bone index.
constexpr std::array<int, 12> kLimbBones = {1, 2, 3, 5, 6, 7, 13, 14, 15, 17, 18, 19};
constexpr std::array<int, 4> kSpineBones = {8, 9, 10, 11};

}  // namespace

ProfessionalDance professional_dance(const std::string& name, int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  ProfessionalDance p;
  p.name = name;
  p.song = augment::aistpp_song_id(name);
  p.frames = frames;
  p.bone_lengths = kAistppBoneLengths;
  p.directions.resize(static_cast<std::size_t>(frames) * kDirectionChannels);
  p.root_positions.resize(static_cast<std::size_t>(frames) * 3);
  for (int b = 0; b < kBoneCount; ++b) {
    const Eigen::Vector3f base = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3f axis = base.unitOrthogonal();
    const float rate = 0.02f + 0.05f * std::abs(u(rng)), phase = 3.0f * u(rng);
    for (int t = 0; t < frames; ++t) {
      const Eigen::AngleAxisf turn(1.2f * std::sin(rate * t + phase), axis);
      Eigen::Map<Eigen::Vector3f>(&p.directions[t * kDirectionChannels + 3 * b]) = turn * base;
    }
  }
  for (int t = 0; t < frames; ++t) {
    p.root_positions[3 * t + 0] = 20.0f * std::sin(0.004f * t + seed);
    p.root_positions[3 * t + 1] = 18.9f + 0.5f * std::sin(0.1f * t);
    p.root_positions[3 * t + 2] = -35.0f + 0.03f * t;
  }
  return p;
}

AmateurRecipe recipe(int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  AmateurRecipe r;
  const int k = std::max(4, frames / 180);
  for (int n = 0; n < k; ++n) r.keys.push_back(static_cast<int>(std::lround(n * (frames - 1.0) / (k - 1))));
  const double reach = std::min(40.0, 0.4 * (frames - 1.0) / (k - 1));  // keys never cross
  for (int n = 0; n < k; ++n) {
    const bool end = n == 0 || n == k - 1;
    r.shifted_keys.push_back(end ? r.keys[n] : r.keys[n] + 2.0 * reach * (u(rng) - 0.5));
    for (int b = 0; b < kBoneCount; ++b) r.weights.push_back(0.3f + 2.0f * u(rng));
  }
  for (const int b : kLimbBones) r.pull[b] = {0.0f, -1.0f, 0.0f};
  for (const int b : kSpineBones) r.pull[b] = {0.0f, 1.0f, 0.0f};
  return r;
}

SongFeatures music(const std::string& song, int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-80.0f, 5.0f);
  SongFeatures s{song, frames, std::vector<float>(static_cast<std::size_t>(frames) * kMelBands)};
  for (auto& v : s.values) v = u(rng);
  return s;
}

DanceSet dance_set(const std::vector<int>& lengths, int copies, std::uint32_t seed) {
  DanceSet set;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    const std::string song = "m" + std::string(1, static_cast<char>('A' + i)) + std::to_string(i);
    const std::string name = "gXX_sBM_cAll_d0" + std::to_string(i) + "_" + song + "_ch01";
    set.professionals.push_back(professional_dance(name, lengths[i], seed + 17 * static_cast<std::uint32_t>(i)));
    set.songs.push_back(music(song, lengths[i] + 30, seed + 5 * static_cast<std::uint32_t>(i)));
    for (int k = 1; k <= copies; ++k) {
      AmateurCopy copy;
      copy.name = name + "_" + std::to_string(k);
      copy.professional = static_cast<int>(i);
      copy.copy = k;
      copy.recipe = recipe(lengths[i], seed + 1000 * k + static_cast<std::uint32_t>(i));
      resynthesise_amateur(set.professionals[i], *copy.recipe, copy);
      set.amateurs.push_back(std::move(copy));
    }
  }
  return set;
}

}  // namespace dancepro::data::synthetic
