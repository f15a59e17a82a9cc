// An `augment` output folder (or ../shared/data/amateur_val, the same schema) as a DanceSet:
// manifest.json names every amateur copy with its professional dance, its song and its recipe
// (key points, their weights per joint and their shifts); the professional BVHs and the songs
// give the rest.
//
// Professionals and copies come in the manifest's order. Each copy gets its recipe (the weights
// of the bone each joint ends; pulls −up for the manifest's limb joints and +up for its spine
// joints, `up` from the manifest's augment config) and its gt_index (<stem>.gt_index.npy); with
// `read_amateur_bvh` also its directions and root track from <stem>.bvh.
#pragma once

#include <filesystem>
#include <string>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/dance_set.hpp"

namespace dancepro::data {

struct AugmentOutputSource {
  std::filesystem::path manifest;  // <folder>/manifest.json
  // Where the copies' <stem>.bvh and .gt_index.npy files are (empty: the manifest's folder;
  // amateur_val keeps its BVHs in an archive, unpacked elsewhere).
  std::filesystem::path amateur_dir;
  std::filesystem::path amateur_gt_dir;  // empty: the manifest's folder
  // Where <professional>.bvh and the songs <id>.mp3 are (empty: the manifest's relative paths).
  std::filesystem::path professional_dir;
  std::filesystem::path music_dir;
  std::string joint_map = "aistpp";  // motion::load_joint_map preset or file
  bool read_amateur_bvh = false;
  int threads = 0;  // 0: all cores
};

// Throws dancepro::Error naming the file for a manifest that augment::read_manifest refuses
// (augment/manifest_reader.hpp: the rules eval reads manifests with too), a missing BVH, song or
// gt_index, a copy whose frame count disagrees with its professional, or a recipe that does not
// validate. Songs are decoded with libsndfile (absent on the GPU machine: caches are made here).
DanceSet read_augment_output(const AugmentOutputSource& source, const audio::FeaturePreset& preset);

}  // namespace dancepro::data
