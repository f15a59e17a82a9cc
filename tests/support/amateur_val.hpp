// The shared amateur_val set (../shared/data/amateur_val, DESIGN §3.1, §6.7) for the tests of every
// module that reads it.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace dancepro::test {

// ../shared/data/amateur_val: manifest.json, metrics.json, the gt_index files, bvh.tar.xz.
std::filesystem::path amateur_val_folder();
// The 80 amateur BVHs, unpacked from bvh.tar.xz once per build tree (build/test-output).
std::filesystem::path amateur_val_bvh_dir();
// metrics.json: the reference metrics of the untouched input.
const nlohmann::json& amateur_val_reference();

}  // namespace dancepro::test
