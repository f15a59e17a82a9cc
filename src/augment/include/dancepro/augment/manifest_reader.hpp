// Reading manifest.json back: the one reader of the format that format_manifest writes
// (manifest.hpp) and ../shared/data/amateur_val follows. The training sets (data/augment_output)
// and the evaluation (eval/amateur_manifest) both take their manifests from here, so a manifest
// that one of them reads the other reads too.
//
// The rules, decided here once: `schema` "amateur_val" and `version` 1; a non-empty `items` list
// whose names are unique; per item every field format_manifest writes that a reader needs, with
// its type (`song` and `song_file` may be null or absent: a dance without a song); `keypoints`,
// `keypoint_shifts` and `keypoint_weights` of one count, each weight row as long as the others;
// `weighted_joints` with its `limb` and `spine` joint indices. Other fields are kept in the file
// for people and are not read. Paths are returned as written (relative to the manifest's folder);
// each reader resolves them against its own folders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dancepro::augment {

inline constexpr const char* kManifestSchema = "amateur_val";
inline constexpr int kManifestVersion = 1;

// One amateur copy as its manifest item records it.
struct ManifestEntry {
  std::string name;              // "<professional>_<k>"
  int copy = 1;                  // `k`, 1-based
  std::string bvh;               // the copy's BVH, as written
  std::string professional;      // the professional dance's name
  std::string professional_bvh;  // as written
  std::optional<std::string> song;       // song id; none for the authors' items without one
  std::optional<std::string> song_file;  // as written; none: a dance without a song file
  std::int64_t frames = 0;       // ≥ 3, the professional's (and the copy's) frame count
  double fps = 60;               // > 0
  std::string gt_index;          // <stem>.gt_index.npy, as written
  std::vector<int> keypoints;                         // key frames
  std::vector<double> keypoint_shifts;                // per key point, frames
  std::vector<std::vector<double>> keypoint_weights;  // [key point][joint of the manifest's skeleton]
};

struct ManifestFile {
  std::filesystem::path file;
  std::string schema;  // kManifestSchema
  int version = 0;     // kManifestVersion
  // dancepro's resolved augment config (YAML text, augment_config_schema); absent in the
  // authors' set, whose parameters are the defaults.
  std::optional<std::string> config;
  std::vector<int> limb_joints;   // weighted_joints.limb: joints pulled down (−up)
  std::vector<int> spine_joints;  // weighted_joints.spine: joints pulled up (+up)
  std::vector<ManifestEntry> items;  // in the file's order
};

// Throws dancepro::Error(file, …) for a file that cannot be opened, is not JSON, or breaks one
// of the rules above; the message names the item ("items[3] (name): missing 'frames'").
ManifestFile read_manifest(const std::filesystem::path& file);

}  // namespace dancepro::augment
