// A set of amateur dances, each with its professional source and its ground-truth alignment, as
// a manifest in the schema of ../shared/data/amateur_val/manifest.json describes them (the
// augmentation's output follows the same schema). Only the fields evaluation needs are read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dancepro::eval {

struct AmateurDance {
  std::string name;                        // e.g. gBR_sBM_cAll_d04_mBR0_ch01_1
  std::filesystem::path bvh;               // the amateur dance
  std::string professional;                // the professional dance's name
  std::filesystem::path professional_bvh;
  std::filesystem::path gt_index;          // float64 [frames]: amateur frame per music frame
  std::filesystem::path song_file;         // empty when the manifest names none
  std::int64_t frames = 0;
  double fps = 60;
};

struct AmateurManifest {
  std::filesystem::path file;
  std::string schema;  // "amateur_val" for the shared set
  int version = 0;
  std::vector<AmateurDance> dances;
};

// Reads `file` (JSON: `schema`, `version` 1, `items[]` with name, bvh, professional,
// professional_bvh, gt_index, frames, fps, optional song_file or null). Item paths are relative to the
// manifest's folder, except `bvh`, which is relative to `amateur_dir` when one is given (the
// shared set keeps its BVHs in an archive, unpacked elsewhere). Paths are resolved, not opened.
// Throws dancepro::Error("FILE: …") on malformed JSON, a missing or mistyped field, an
// unsupported version, duplicate names or no items.
AmateurManifest read_amateur_manifest(const std::filesystem::path& file,
                                      const std::filesystem::path& amateur_dir = {});

}  // namespace dancepro::eval
