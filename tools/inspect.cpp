// inspect: what a BVH file holds — joints, channels, frames, rate, duration — as text or JSON,
// and optionally the file written back by dancepro's writer (a check that it round-trips, or a
// clean-up of a file another exporter wrote).
//
//   inspect FILE.bvh [--json] [--skeleton PRESET|MAP.yaml|auto] [--rewrite OUT.bvh [--decimals N]]
//
// --skeleton shows which joint plays each of the 21 canonical roles under a joint map
// (joint_map.hpp; presets in configs/skeletons/), and which roles are missing or misplaced;
// `auto` names the first preset that matches completely.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/io/utf8.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace {

using dancepro::motion::BvhFile;
using dancepro::motion::BvhJoint;
using dancepro::motion::JointMap;
using dancepro::motion::JointMapMatch;
using dancepro::motion::kCanonicalRoles;

std::string channel_list(const BvhJoint& joint) {
  std::string text;
  for (const auto c : joint.channels) {
    if (!text.empty()) text += ' ';
    text += dancepro::motion::channel_name(c);
  }
  return text;
}

int end_site_count(const BvhFile& bvh) {
  int count = 0;
  for (const BvhJoint& joint : bvh.joints) count += joint.end_site ? 1 : 0;
  return count;
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// JSON holds only UTF-8, and a BVH's joint names and a path are bytes (Latin-1 exporters):
// bytes that are not UTF-8 are written as \xNN.
std::string json_text(std::string_view text) { return dancepro::io::escape_invalid_utf8(text); }

nlohmann::json summary_json(const std::string& path, const BvhFile& bvh) {
  nlohmann::json joints = nlohmann::json::array();
  for (const BvhJoint& joint : bvh.joints) {
    nlohmann::json channels = nlohmann::json::array();
    for (const auto c : joint.channels) channels.push_back(dancepro::motion::channel_name(c));
    joints.push_back({{"name", json_text(joint.name)},
                      {"parent", joint.parent},
                      {"offset", vector_json(joint.offset)},
                      {"channels", channels},
                      {"end_site", joint.end_site ? vector_json(*joint.end_site) : nlohmann::json()}});
  }
  return {{"file", json_text(path)},
          {"joints", joints},
          {"channels", bvh.channel_count()},
          {"frames", bvh.frame_count},
          {"frame_time", bvh.frame_time},
          {"fps", bvh.fps()},
          {"duration", bvh.duration()}};
}

// The map named by --skeleton: a preset, a YAML file, or `auto` (the first complete preset).
JointMap skeleton_map(const std::string& which, const dancepro::motion::Skeleton& skeleton,
                      const std::string& path) {
  if (which != "auto") return dancepro::motion::load_joint_map(which);
  if (auto detected = dancepro::motion::detect_joint_map(skeleton)) return *detected;
  throw dancepro::Error(path, "no skeleton preset matches every canonical role (--skeleton auto)");
}

std::string role_state(const JointMapMatch& match, int role) {
  for (const int r : match.misplaced)
    if (r == role) return "misplaced";
  return match.joints[static_cast<std::size_t>(role)] < 0 ? "missing" : "found";
}

nlohmann::json skeleton_json(const JointMap& map, const JointMapMatch& match,
                             const dancepro::motion::Skeleton& skeleton) {
  nlohmann::json roles = nlohmann::json::array();
  for (int r = 0; r < dancepro::motion::kCanonicalJointCount; ++r) {
    const int joint = match.joints[static_cast<std::size_t>(r)];
    roles.push_back({{"role", kCanonicalRoles[static_cast<std::size_t>(r)]},
                     {"joint", joint < 0 ? nlohmann::json() : nlohmann::json(json_text(skeleton.names[static_cast<std::size_t>(joint)]))},
                     {"state", role_state(match, r)}});
  }
  return {{"map", json_text(map.name)}, {"map_file", json_text(map.source)}, {"complete", match.complete()},
          {"roles", roles}};
}

void print_skeleton(const JointMap& map, const JointMapMatch& match,
                    const dancepro::motion::Skeleton& skeleton) {
  std::printf("skeleton map %s (%s): %s, %zu of %d roles missing, %zu misplaced\n", map.name.c_str(),
              map.source.c_str(), match.complete() ? "complete" : "incomplete", match.missing().size(),
              dancepro::motion::kCanonicalJointCount, match.misplaced.size());
  for (int r = 0; r < dancepro::motion::kCanonicalJointCount; ++r) {
    const int joint = match.joints[static_cast<std::size_t>(r)];
    const std::string role(kCanonicalRoles[static_cast<std::size_t>(r)]);
    const std::string state = role_state(match, r);
    const char* name = joint < 0 ? "-" : skeleton.names[static_cast<std::size_t>(joint)].c_str();
    if (state == "found")
      std::printf("  %-18s %s\n", role.c_str(), name);
    else
      std::printf("  %-18s %s  (%s)\n", role.c_str(), name, state.c_str());
  }
}

std::string preset_list() {
  std::string names;
  for (const auto& preset : dancepro::motion::joint_map_presets()) {
    if (!names.empty()) names += ", ";
    names += preset;
  }
  return names;
}

// The joint tree is drawn by indenting names two spaces per level, in a column as wide as the
// widest name. Both are capped, so that the output stays linear in the file's size: a
// 100,000-level chain once took 55 s and ~20 GB (each line padded to 200,000 columns). Deeper
// joints show their depth instead; longer names run past the column.
constexpr std::size_t kIndentedLevels = 16;
constexpr std::size_t kNameColumn = 48;

// (A name is the file's bytes: a NUL or a control character in it is shown as \xNN.)
std::string indented_name(const BvhJoint& joint, std::size_t depth) {
  const std::string name = dancepro::io::printable(joint.name);
  if (depth <= kIndentedLevels) return std::string(2 * depth, ' ') + name;
  return std::string(2 * kIndentedLevels, ' ') + "[depth " + std::to_string(depth) + "] " + name;
}

void print_summary(const std::string& path, const BvhFile& bvh) {
  int roots = 0;
  for (const BvhJoint& joint : bvh.joints) roots += joint.parent < 0 ? 1 : 0;
  std::printf("%s\n", path.c_str());
  std::printf("joints: %d (%d root%s, %d End Sites)\n", bvh.joint_count(), roots,
              roots == 1 ? "" : "s", end_site_count(bvh));
  std::printf("channels: %d per frame\n", bvh.channel_count());
  std::printf("frames: %lld at %.3f fps (Frame Time %g s), duration %.3f s\n",
              static_cast<long long>(bvh.frame_count), bvh.fps(), bvh.frame_time, bvh.duration());
  // Names indented by depth, in a column as wide as the widest (both capped, above).
  std::vector<std::string> names;
  std::vector<std::size_t> depth(bvh.joints.size(), 0);
  std::size_t width = 0;
  for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    if (joint.parent >= 0) depth[j] = depth[static_cast<std::size_t>(joint.parent)] + 1;
    names.push_back(indented_name(joint, depth[j]));
    width = std::min(kNameColumn, std::max(width, names.back().size()));
  }
  for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    std::printf("%4zu  %-*s  %s%s\n", j, static_cast<int>(width), names[j].c_str(),
                channel_list(joint).c_str(), joint.end_site ? "  (End Site)" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Show what a BVH file holds: joints, channels, frames, rate, duration."};
  std::string input;
  bool json = false;
  std::string skeleton_arg;
  std::string rewrite;
  int decimals = 6;
  // Not ->required()->check(CLI::ExistingFile): CLI11 names the option in its messages, which
  // printed the placeholder "error: FILE: File does not exist: …"; the reader names the file.
  app.add_option("FILE", input, "BVH file");
  app.add_flag("--json", json, "print the summary as JSON");
  app.add_option("--skeleton", skeleton_arg,
                 "joint map to apply: a preset (" + preset_list() + "), a YAML map, or auto");
  app.add_option("--rewrite", rewrite, "write the file back with dancepro's writer (atomically)");
  app.add_option("--decimals", decimals, "digits after the point for --rewrite's MOTION values, or -1 "
                                         "for the shortest text that reads back exactly")
      ->check(CLI::Range(-1, 17));
  return dancepro::io::run_tool(app, argc, argv, [&] {
    if (input.empty()) throw dancepro::Error("give the BVH file to inspect: inspect FILE.bvh [--json]");
    const BvhFile bvh = dancepro::motion::read_bvh(input);
    // The map is resolved before anything is printed, so that a bad --skeleton prints only the error.
    std::optional<dancepro::motion::Skeleton> skeleton;
    std::optional<JointMap> map;
    std::optional<JointMapMatch> match;
    if (!skeleton_arg.empty()) {
      skeleton = dancepro::motion::skeleton_from_bvh(bvh);
      map = skeleton_map(skeleton_arg, *skeleton, input);
      match = dancepro::motion::match_joint_map(*map, *skeleton);
    }
    if (json) {
      nlohmann::json summary = summary_json(input, bvh);
      if (match) summary["skeleton"] = skeleton_json(*map, *match, *skeleton);
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      print_summary(input, bvh);
      if (match) print_skeleton(*map, *match, *skeleton);
    }
    if (!rewrite.empty()) dancepro::motion::write_bvh(rewrite, bvh, {.decimals = decimals});
    return 0;
  });
}
