// A set of amateur dances, each with its professional source and its ground-truth alignment, as
// a manifest in the schema of ../shared/data/amateur_val/manifest.json describes them (the
// augmentation's output follows the same schema). Only the fields evaluation needs are kept.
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

// Reads `file` with augment::read_manifest (augment/manifest_reader.hpp: the one reader of the
// format, whose rules the training sets follow too) and resolves the item paths: relative to the
// manifest's folder, except `bvh`, which is relative to `amateur_dir` when one is given (the
// shared set keeps its BVHs in an archive, unpacked elsewhere). Paths are resolved, not opened.
// Throws dancepro::Error("FILE: …") for a manifest that breaks the reader's rules.
AmateurManifest read_amateur_manifest(const std::filesystem::path& file,
                                      const std::filesystem::path& amateur_dir = {});

}  // namespace dancepro::eval
