#include "dancepro/data/augment_output.hpp"

#include <algorithm>
#include <map>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/augment/manifest_reader.hpp"
#include "dancepro/data/song_features.hpp"
#include "dancepro/data/network_inputs.hpp"
#include "dancepro/io/config.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/motion.hpp"
#include "parallel_for.hpp"

namespace dancepro::data {
namespace {

namespace fs = std::filesystem;

// A dance of the set: its network inputs and its canonical joints (for the recipe's indices).
struct ReadDance {
  DanceArrays arrays;
  motion::CanonicalJoints canonical{};
};

ReadDance read_dance(const fs::path& path, const motion::JointMap& map) {
  const motion::Motion m = motion::motion_from_bvh(motion::read_bvh(path));
  ReadDance d;
  d.canonical = motion::resolve_canonical_joints(map, m.skeleton, path.string());
  d.arrays = dance_arrays(m, d.canonical);
  return d;
}

fs::path resolved(const fs::path& dir, const fs::path& base, const std::string& relative, const std::string& file) {
  return dir.empty() ? base / relative : dir / file;
}

// The recipe of one manifest item: joint-indexed weights and classes become bone-indexed.
AmateurRecipe recipe_of(const augment::ManifestEntry& item, const motion::CanonicalJoints& canonical,
                        const std::vector<int>& limb, const std::vector<int>& spine,
                        const Eigen::Vector3f& up, int frames, const std::string& origin) {
  AmateurRecipe r;
  r.keys = item.keypoints;
  // The reader has checked that keys, shifts and weight rows agree in count, and the rows in
  // length; the skeleton's joints must lie inside a row.
  for (std::size_t n = 0; n < r.keys.size(); ++n) r.shifted_keys.push_back(r.keys[n] + item.keypoint_shifts[n]);
  // The manifest rounds shifts to 6 decimals; the ends are exact by construction.
  if (!r.keys.empty()) {
    r.shifted_keys.front() = r.keys.front();
    r.shifted_keys.back() = r.keys.back();
  }
  for (std::size_t n = 0; n < r.keys.size(); ++n)
    for (int b = 0; b < kBoneCount; ++b) {
      const auto joint = static_cast<std::size_t>(canonical[b + 1]);
      if (joint >= item.keypoint_weights[n].size())
        throw Error(origin, item.name + ": keypoint_weights rows have " + std::to_string(item.keypoint_weights[n].size()) +
                                " joints, the skeleton's joint " + std::to_string(joint) + " is not among them");
      r.weights.push_back(static_cast<float>(item.keypoint_weights[n][joint]));
    }
  for (int b = 0; b < kBoneCount; ++b) {
    const int joint = canonical[b + 1];
    Eigen::Vector3f pull = Eigen::Vector3f::Zero();
    if (std::find(limb.begin(), limb.end(), joint) != limb.end()) pull = -up;
    if (std::find(spine.begin(), spine.end(), joint) != spine.end()) pull = up;
    r.pull[b] = {pull.x(), pull.y(), pull.z()};
  }
  try {
    validate_recipe(r, frames);
  } catch (const Error& e) {
    throw Error(origin, item.name + ": " + e.message());
  }
  return r;
}

}  // namespace

DanceSet read_augment_output(const AugmentOutputSource& source, const audio::FeaturePreset& preset) {
  const std::string origin = source.manifest.string();
  // The rules of the format are the reader's (augment/manifest_reader.hpp), the same that
  // eval reads its manifests with.
  const augment::ManifestFile manifest = augment::read_manifest(source.manifest);
  const fs::path base = source.manifest.parent_path();
  const motion::JointMap map = motion::load_joint_map(source.joint_map);

  DanceSet set;
  set.music_preset = preset;
  augment::AugmentConfig augment_config;  // the manifest's `config` when it has one (dancepro's)
  if (manifest.config) io::apply_config_text(augment::augment_config_schema(augment_config), *manifest.config, origin);
  const Eigen::Vector3f up = Eigen::Vector3d(augment_config.spatial.up[0], augment_config.spatial.up[1],
                                             augment_config.spatial.up[2]).normalized().cast<float>();
  const auto& items = manifest.items;

  // Professionals, in order of first appearance, read in parallel.
  std::map<std::string, int> professional_index;
  std::vector<const augment::ManifestEntry*> first_item;
  for (const auto& item : items)
    if (professional_index.emplace(item.professional, static_cast<int>(first_item.size())).second) first_item.push_back(&item);
  std::vector<ReadDance> arrays(first_item.size());
  parallel_for(static_cast<int>(first_item.size()), source.threads, [&](int i) {
    const augment::ManifestEntry& item = *first_item[i];
    arrays[i] = read_dance(resolved(source.professional_dir, base, item.professional_bvh, item.professional + ".bvh"), map);
  });
  for (std::size_t i = 0; i < first_item.size(); ++i) {
    ProfessionalDance p;
    p.name = first_item[i]->professional;
    p.song = first_item[i]->song ? *first_item[i]->song : augment::aistpp_song_id(p.name);
    p.frames = arrays[i].arrays.frames;
    p.bone_lengths = arrays[i].arrays.bone_lengths;
    p.directions = std::move(arrays[i].arrays.directions);
    p.root_positions = std::move(arrays[i].arrays.root_positions);
    set.professionals.push_back(std::move(p));
  }

  // Copies.
  set.amateurs.resize(items.size());
  parallel_for(static_cast<int>(items.size()), source.threads, [&](int i) {
    const augment::ManifestEntry& item = items[static_cast<std::size_t>(i)];
    AmateurCopy& copy = set.amateurs[i];
    copy.name = item.name;
    copy.copy = item.copy;
    copy.professional = professional_index.at(item.professional);
    const ProfessionalDance& p = set.professionals[copy.professional];
    if (item.frames != p.frames)
      throw Error(origin, copy.name + ": " + std::to_string(item.frames) + " frames, its professional has " + std::to_string(p.frames));
    copy.recipe = recipe_of(item, arrays[copy.professional].canonical, manifest.limb_joints, manifest.spine_joints, up, p.frames, origin);
    const fs::path gt_path = (source.amateur_gt_dir.empty() ? base : source.amateur_gt_dir) / item.gt_index;
    copy.gt_index = io::read_npy(gt_path).to<double>();
    if (copy.gt_index.size() != static_cast<std::size_t>(p.frames))
      throw Error(gt_path.string(), "has " + std::to_string(copy.gt_index.size()) + " values for " + std::to_string(p.frames) + " frames");
    if (source.read_amateur_bvh) {
      const fs::path bvh = (source.amateur_dir.empty() ? base : source.amateur_dir) / item.bvh;
      DanceArrays a = read_dance(bvh, map).arrays;
      if (a.frames != p.frames) throw Error(bvh.string(), "frame count differs from its professional's");
      copy.directions = std::move(a.directions);
      copy.root_positions = std::move(a.root_positions);
    }
  });

  // Songs, each once.
  std::vector<std::pair<std::string, fs::path>> songs;
  for (const auto& item : items) {
    const std::string song = set.professionals[professional_index.at(item.professional)].song;
    if (std::any_of(songs.begin(), songs.end(), [&](const auto& s) { return s.first == song; })) continue;
    if (source.music_dir.empty() && !item.song_file) throw Error(origin, "no song file for '" + song + "': pass a music folder");
    songs.emplace_back(song, source.music_dir.empty() ? base / *item.song_file : source.music_dir / (song + ".mp3"));
  }
  set.songs.resize(songs.size());
  parallel_for(static_cast<int>(songs.size()), source.threads, [&](int i) {
    set.songs[i] = song_features(songs[i].first, audio::decode_audio(songs[i].second), preset);
  });
  return set;
}

}  // namespace dancepro::data
