// manifest.json in the amateur_val schema, with the run's seed, config and skipped inputs.
#include "dancepro/augment/manifest.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "dancepro/io/error.hpp"
#include "dancepro/io/utf8.hpp"

namespace dancepro::augment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double round6(double x) { return std::round(x * 1e6) / 1e6; }

// `path` relative to `base` where both can be made absolute; otherwise as given.
std::string relative_to(const fs::path& path, const fs::path& base) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(path, ec);
  if (ec) return path.string();
  const fs::path b = fs::weakly_canonical(base, ec);
  if (ec) return path.string();
  const fs::path r = a.lexically_relative(b);
  return r.empty() ? a.string() : r.string();
}

json indices_of(const std::vector<BoneClass>& classes, BoneClass wanted) {
  json out = json::array();
  for (std::size_t j = 0; j < classes.size(); ++j)
    if (classes[j] == wanted) out.push_back(j);
  return out;
}

json parameters(const AugmentConfig& c) {
  // The authors' argument names (generate_long_seq_dataset.py), for readers of amateur_val.
  return {{"beat_pad", c.keys.spacing},
          {"ampli_alpha", c.spatial.alpha},
          {"ampli_beta", c.spatial.beta},
          {"rhy_alpha", c.temporal.alpha},
          {"rhy_beta", c.temporal.beta},
          {"fixed_in_code",
           {{"calc_kine_beat", {{"threshold_down", c.beats.threshold}, {"threshold", c.beats.min_gap}}},
            {"min_keypoints", c.keys.min_count},
            {"ik", "JacobianInverseKinematics(iterations=" + std::to_string(c.ik.iterations) +
                       ", damping=" + std::to_string(c.ik.damping) + ", translate=False)"}}}};
}

json item_json(const ManifestItem& item, const fs::path& out_dir,
               const std::vector<std::string>& common_joints) {
  const std::string stem = amateur_stem(item.input.name, item.copy);
  const std::size_t joints = item.joint_names.size();
  json weights = json::array();
  for (std::size_t n = 0; n < item.keys.frames.size(); ++n) {
    json row = json::array();
    for (std::size_t j = 0; j < joints; ++j) row.push_back(round6(item.key_weights[n * joints + j]));
    weights.push_back(std::move(row));
  }
  json shifts = json::array();
  for (const double s : item.shifts) shifts.push_back(round6(s));
  json out = {
      {"name", stem},
      {"k", item.copy},
      {"bvh", stem + ".bvh"},
      {"professional", item.input.name},
      {"professional_bvh", relative_to(item.input.bvh, out_dir)},
      {"song", item.input.song.empty() ? json() : json(item.input.song)},
      {"song_file", item.input.song_file.empty() ? json() : json(relative_to(item.input.song_file, out_dir))},
      {"frames", item.frames},
      {"fps", item.fps},
      {"gt_index", stem + ".gt_index.npy"},
      {"seed", item.seed},
      {"split_index", item.input.split_index},
      {"kinematic_beats", item.beats},
      {"keypoints", item.keys.frames},
      {"keypoints_snapped_to_beats", item.keys.snapped},
      {"keypoint_shifts", std::move(shifts)},
      {"keypoint_weights", std::move(weights)},
      {"shift_draws", item.shift_draws},
      {"lerp_sign_flip_frames", item.hemisphere_flips},
      {"gt_last_value_changed_by_floor", item.gt_last_floored},
  };
  if (item.joint_names != common_joints) out["joints"] = item.joint_names;
  return out;
}

}  // namespace

std::string amateur_stem(const std::string& dance_name, int copy) {
  return dance_name + "_" + std::to_string(copy);
}

std::string format_manifest(const ManifestContext& context, std::span<const ManifestItem> items,
                            std::span<const SkippedInput> skipped) {
  AugmentConfig config = context.config;  // the schema binds to a mutable struct
  const std::vector<std::string> joints = items.empty() ? std::vector<std::string>{} : items[0].joint_names;
  const std::vector<BoneClass> classes = items.empty() ? std::vector<BoneClass>{} : items[0].classes;
  const bool numpy = rng_stream_of(config) == RngStream::Numpy;

  json manifest = {
      {"schema", "amateur_val"},
      {"version", 1},
      {"generator", std::string("dancepro augment ") + DANCEPRO_VERSION},
      {"dancepro_version", DANCEPRO_VERSION},
      {"parameters", parameters(config)},
      {"config", io::dump_config(augment_config_schema(config), false)},
      {"quirks", config.quirks},
      {"seed", context.seed},
      {"copies", context.copies},
      {"seed_rule", numpy ? "np.random.seed(seed + 1000*k + split_index), the authors' numpy stream"
                          : "MT19937 seeded by std::seed_seq{lo32, hi32} of splitmix64(splitmix64("
                            "splitmix64(seed) ^ fnv1a64(name)) ^ k); uniform doubles as numpy's "
                            "random_sample; draws: joints x keys weights, then keys-2 shifts per attempt"},
      {"bvh_format",
       {{"hierarchy", "copied from the professional BVH (same joints, offsets, channel orders)"},
        {"frame_time", "the professional's, same frame count"},
        {"values", "%." + std::to_string(config.bvh_decimals) + "f"},
        {"euler_from_quaternion", "normalised quaternion to the file's Euler channel order"}}},
      {"gt_index",
       {{"dtype", "float64"},
        {"shape", "[frames]"},
        {"meaning", "gt_index[j] = fractional AMATEUR frame index at which professional/music frame j is performed"}}},
      {"joints", joints},
      {"weighted_joints",
       {{"limb", indices_of(classes, BoneClass::Limb)}, {"spine", indices_of(classes, BoneClass::Spine)}}},
      {"keypoint_fields",
       {{"keypoints", "frames of the key points (first = 0, last = frames-1)"},
        {"keypoints_snapped_to_beats", "false where the uniform fallback ran"},
        {"keypoint_weights", "[n_keypoints][joints] spatial weight at each key point (6 decimals)"},
        {"keypoint_shifts", "[n_keypoints] temporal shift in frames: knot - key point (6 decimals)"},
        {"shift_draws", "attempts the shift draw needed"},
        {"lerp_sign_flip_frames", "amateur frames blended across opposite-sign quaternions"}}},
  };
  json list = json::array();
  for (const auto& item : items) list.push_back(item_json(item, context.out_dir, joints));
  manifest["items"] = std::move(list);
  json skipped_list = json::array();
  // A reason may quote a path, and paths are bytes: JSON holds only UTF-8.
  for (const auto& s : skipped)
    skipped_list.push_back({{"name", io::escape_invalid_utf8(s.name)}, {"reason", io::escape_invalid_utf8(s.reason)}});
  manifest["skipped"] = std::move(skipped_list);
  try {
    return manifest.dump(1) + "\n";
  } catch (const json::type_error& e) {
    // list_dances skips dances whose names or paths are not UTF-8, so this is a path the run
    // itself made (the output folder's): say which text it was, not nlohmann's byte index.
    throw Error((context.out_dir / "manifest.json").string(),
                std::string("cannot be written: a path in it is not valid UTF-8 (") + e.what() + ")");
  }
}

}  // namespace dancepro::augment
