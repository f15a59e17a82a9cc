#include "feedback_dances.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/motion/motion.hpp"
#include "support/amateur_val.hpp"

namespace dancepro::pipeline::testing {

motion::BvhFile delayed(const motion::BvhFile& bvh, int frames) {
  motion::BvhFile out = bvh;
  const auto width = static_cast<std::size_t>(bvh.channel_count());
  for (std::int64_t t = 0; t < bvh.frame_count; ++t) {
    const std::int64_t from = std::max<std::int64_t>(t - frames, 0);
    std::copy_n(bvh.values.begin() + static_cast<std::ptrdiff_t>(from * width), width,
                out.values.begin() + static_cast<std::ptrdiff_t>(t * width));
  }
  return out;
}

motion::BvhFile limb_scaled(const motion::BvhFile& bvh, const std::string& joint, double factor) {
  motion::BvhFile out = bvh;
  const auto below = [&](int j) {
    for (int p = bvh.joints[j].parent; p >= 0; p = bvh.joints[p].parent)
      if (bvh.joints[p].name == joint) return true;
    return false;
  };
  for (int j = 0; j < out.joint_count(); ++j) {
    if (below(j)) out.joints[j].offset *= factor;
    if ((below(j) || out.joints[j].name == joint) && out.joints[j].end_site) *out.joints[j].end_site *= factor;
  }
  return out;
}

CanonicalTrack aistpp_track(const motion::BvhFile& bvh) {
  return canonical_track(motion::motion_from_bvh(bvh), motion::kAistppCanonicalJoints);
}

std::vector<int> isolated_kinematic_beats(const CanonicalTrack& track, int first, int last, int gap) {
  const std::vector<int> beats = kinematic_beats(track);
  std::vector<int> out;
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const bool alone = (i == 0 || beats[i] - beats[i - 1] > gap) && (i + 1 == beats.size() || beats[i + 1] - beats[i] > gap);
    if (alone && beats[i] >= first && beats[i] <= last) out.push_back(beats[i]);
  }
  return out;
}

std::filesystem::path small_amateur_manifest(const std::filesystem::path& dir, int count) {
  nlohmann::json manifest = nlohmann::json::parse(std::ifstream(test::amateur_val_folder() / "manifest.json"));
  nlohmann::json items = nlohmann::json::array();
  for (int i = 0; i < count; ++i) {
    nlohmann::json item = manifest["items"][static_cast<std::size_t>(i)];
    for (const char* key : {"professional_bvh", "gt_index", "song_file"})
      item[key] = (test::amateur_val_folder() / item[key].get<std::string>()).lexically_normal().string();
    items.push_back(item);
  }
  manifest["items"] = items;
  const std::filesystem::path file = dir / "manifest.json";
  std::ofstream(file) << manifest.dump();
  return file;
}

void professional_predictions(const std::filesystem::path& manifest, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const eval::AmateurDance& item : eval::read_amateur_manifest(manifest, test::amateur_val_bvh_dir()).dances) {
    std::filesystem::copy_file(item.professional_bvh, dir / (item.name + ".bvh"));
    std::filesystem::copy_file(item.gt_index, dir / (item.name + ".alignment.npy"));
  }
}

}  // namespace dancepro::pipeline::testing
