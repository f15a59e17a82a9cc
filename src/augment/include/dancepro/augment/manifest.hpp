// manifest.json of an `augment` output folder, in the schema of
// ../shared/data/amateur_val/manifest.json ("amateur_val", version 1: per item the professional
// BVH and song, frames, fps, seed, kinematic beats, key points, their weights and shifts), plus
// what makes a run reproducible: the dancepro version, the seed, the copies, the resolved config,
// and the inputs that were skipped and why.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/augment/key_frames.hpp"
#include "dancepro/augment/spatial_disturbance.hpp"

namespace dancepro::augment {

// One amateur copy as the manifest records it.
struct ManifestItem {
  DanceInput input;
  int copy = 1;                           // k, 1-based (the authors' non_k)
  std::uint64_t seed = 0;                 // copy_seed of this copy
  int frames = 0;
  double fps = 60;
  std::vector<std::string> joint_names;   // the professional skeleton's joints
  std::vector<BoneClass> classes;         // per joint
  std::vector<int> beats;
  KeyFrames keys;
  std::vector<double> key_weights;        // keys × joints, key-major
  std::vector<double> shifts;             // per key point, frames
  int shift_draws = 0;
  int hemisphere_flips = 0;
  bool gt_last_floored = false;
};

// "<name>_<k>": the stem of a copy's files <stem>.bvh and <stem>.gt_index.npy.
std::string amateur_stem(const std::string& dance_name, int copy);

struct ManifestContext {
  std::filesystem::path out_dir;  // the folder the manifest lies in; other paths are made relative
  std::uint64_t seed = 0;
  int copies = 4;
  AugmentConfig config;
};

// The manifest as JSON text (indented by one space, as amateur_val). Items in the given order; weights and shifts
// rounded to 6 decimals (as in amateur_val).
std::string format_manifest(const ManifestContext& context, std::span<const ManifestItem> items,
                            std::span<const SkippedInput> skipped);

}  // namespace dancepro::augment
