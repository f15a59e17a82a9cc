// The shared data the augment tests read (../shared/data), defined once for the suite.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "support/test_paths.hpp"

namespace dancepro::augment {

// The professional AIST++ dances (BVH) of the shared val/test set.
inline std::filesystem::path professional_bvh_dir() { return test::shared_dir() / "data/aistpp/bvh"; }

// The authors' 80 amateur val copies: their recipes (seeds, key frames, weights, shifts).
inline nlohmann::json amateur_val_manifest() {
  std::ifstream in(test::shared_dir() / "data/amateur_val/manifest.json");
  return nlohmann::json::parse(in);
}

}  // namespace dancepro::augment
