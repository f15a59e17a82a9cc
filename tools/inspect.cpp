// inspect: what a BVH file holds — joints, channels, frames, rate, duration — as text or JSON,
// and optionally the file written back by dancepro's writer (a check that it round-trips, or a
// clean-up of a file another exporter wrote).
//
//   inspect FILE.bvh [--json] [--skeleton PRESET|MAP.yaml|auto] [--rewrite OUT.bvh [--decimals N]]
//
// --skeleton shows which joint plays each of the 21 canonical roles under a joint map
// (joint_map.hpp; presets in configs/skeletons/), which tips are End Sites and which roles the
// rig synthesises (canonical_rig.hpp), the detected up axis and units — or, when the skeleton
// cannot be mapped, which roles are missing or misplaced; `auto` takes the preset that finds most.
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
#include "dancepro/motion/canonical_rig.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/motion.hpp"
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

// What --skeleton shows: the map, what it finds, and the rig built from it (or why none can be).
struct SkeletonView {
  JointMap map;
  JointMapMatch match;
  std::optional<dancepro::motion::CanonicalRig> rig;
  std::string rig_error;
};

SkeletonView skeleton_view(const std::string& which, const BvhFile& bvh, const std::string& path) {
  const dancepro::motion::Skeleton skeleton = dancepro::motion::skeleton_from_bvh(bvh);
  SkeletonView view;
  if (which == "auto") {
    auto best = dancepro::motion::best_joint_map(skeleton);
    if (!best) throw dancepro::Error(path, dancepro::motion::no_preset_fits(skeleton));
    view.map = std::move(best->first);
    view.match = std::move(best->second);
  } else {
    view.map = dancepro::motion::load_joint_map(which);
    view.match = dancepro::motion::match_joint_map(view.map, skeleton);
  }
  dancepro::motion::RigOptions options;
  options.skeleton = which;
  try {
    view.rig = dancepro::motion::make_rig(skeleton, options, path);
    dancepro::motion::frame_rig(*view.rig, dancepro::motion::motion_from_bvh(bvh), options, path);
  } catch (const dancepro::Error& e) {
    view.rig.reset();
    view.rig_error = e.message();
  }
  return view;
}

// A role's state: found, end site, synthesised (the rig's), or missing, misplaced (the map's).
std::string role_state(const SkeletonView& view, int role) {
  if (view.rig) {
    const auto source = view.rig->sources[static_cast<std::size_t>(role)];
    return source == dancepro::motion::RoleSource::Joint ? "found" : dancepro::motion::role_source_name(source);
  }
  for (const int r : view.match.misplaced)
    if (r == role) return "misplaced";
  return view.match.joints[static_cast<std::size_t>(role)] < 0 && view.match.end_sites[static_cast<std::size_t>(role)] < 0
             ? "missing"
             : "found";
}

// The joint a role is shown with: its joint, or the joint whose End Site or below which it is.
std::string role_joint(const SkeletonView& view, int role) {
  const auto r = static_cast<std::size_t>(role);
  if (view.rig) {
    const auto& rig = *view.rig;
    const int joint = rig.canonical[r];
    if (rig.sources[r] == dancepro::motion::RoleSource::Joint) return rig.skeleton.names[static_cast<std::size_t>(joint)];
    return rig.skeleton.names[static_cast<std::size_t>(rig.skeleton.parents[static_cast<std::size_t>(joint)])];
  }
  return "";
}

nlohmann::json skeleton_json(const SkeletonView& view, const dancepro::motion::Skeleton& skeleton) {
  nlohmann::json roles = nlohmann::json::array();
  for (int r = 0; r < dancepro::motion::kCanonicalJointCount; ++r) {
    const int joint = view.match.joints[static_cast<std::size_t>(r)];
    std::string name = view.rig ? role_joint(view, r) : joint < 0 ? "" : skeleton.names[static_cast<std::size_t>(joint)];
    roles.push_back({{"role", kCanonicalRoles[static_cast<std::size_t>(r)]},
                     {"joint", name.empty() ? nlohmann::json() : nlohmann::json(json_text(name))},
                     {"state", role_state(view, r)}});
  }
  nlohmann::json out = {{"map", json_text(view.map.name)}, {"map_file", json_text(view.map.source)}, {"complete", view.rig.has_value()},
                        {"roles", roles}};
  if (view.rig) {
    out["assumed"] = view.rig->assumptions();
    out["up_axis"] = view.rig->up_axis;
    out["facing_axis"] = view.rig->facing_axis;
    out["units"] = view.rig->units.empty() ? nlohmann::json() : nlohmann::json(view.rig->units);
    out["metres_per_unit"] = view.rig->metres_per_unit;
  } else {
    out["why_not"] = view.rig_error;
  }
  return out;
}

void print_skeleton(const SkeletonView& view, const dancepro::motion::Skeleton& skeleton) {
  int end_sites = 0, synthesised = 0;
  for (int r = 0; r < dancepro::motion::kCanonicalJointCount; ++r) {
    end_sites += role_state(view, r) == "end site";
    synthesised += role_state(view, r) == "synthesised";
  }
  std::printf("skeleton map %s (%s): %s, %zu of %d roles missing, %zu misplaced, %d from End Sites, %d synthesised\n",
              view.map.name.c_str(), view.map.source.c_str(), view.rig ? "complete" : "incomplete",
              view.rig ? 0 : view.match.missing().size(), dancepro::motion::kCanonicalJointCount,
              view.rig ? 0 : view.match.misplaced.size(), end_sites, synthesised);
  for (int r = 0; r < dancepro::motion::kCanonicalJointCount; ++r) {
    const std::string role(kCanonicalRoles[static_cast<std::size_t>(r)]);
    const std::string state = role_state(view, r);
    const int joint = view.match.joints[static_cast<std::size_t>(r)];
    const std::string name = view.rig ? role_joint(view, r) : joint < 0 ? "-" : skeleton.names[static_cast<std::size_t>(joint)];
    if (state == "found")
      std::printf("  %-18s %s\n", role.c_str(), name.c_str());
    else if (state == "end site")
      std::printf("  %-18s %s  (its End Site)\n", role.c_str(), name.c_str());
    else if (state == "synthesised")
      std::printf("  %-18s %s  (synthesised from it)\n", role.c_str(), name.c_str());
    else
      std::printf("  %-18s %s  (%s)\n", role.c_str(), name.c_str(), state.c_str());
  }
  if (view.rig) {
    for (const std::string& note : view.rig->assumptions()) std::printf("assumed: %s\n", note.c_str());
  } else {
    std::printf("not usable: %s\n", view.rig_error.c_str());
  }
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
                 "joint map to apply: a preset (" + dancepro::motion::joint_map_preset_list() + "), a YAML map, or auto");
  app.add_option("--rewrite", rewrite, "write the file back with dancepro's writer (atomically)");
  app.add_option("--decimals", decimals, "digits after the point for --rewrite's MOTION values, or -1 "
                                         "for the shortest text that reads back exactly")
      ->check(CLI::Range(-1, 17));
  return dancepro::io::run_tool(app, argc, argv, [&] {
    if (input.empty()) throw dancepro::Error("give the BVH file to inspect: inspect FILE.bvh [--json]");
    const BvhFile bvh = dancepro::motion::read_bvh(input);
    // The map is resolved before anything is printed, so that a bad --skeleton prints only the error.
    std::optional<SkeletonView> view;
    if (!skeleton_arg.empty()) view = skeleton_view(skeleton_arg, bvh, input);
    if (json) {
      nlohmann::json summary = summary_json(input, bvh);
      if (view) summary["skeleton"] = skeleton_json(*view, dancepro::motion::skeleton_from_bvh(bvh));
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      print_summary(input, bvh);
      if (view) print_skeleton(*view, dancepro::motion::skeleton_from_bvh(bvh));
    }
    if (!rewrite.empty()) dancepro::motion::write_bvh(rewrite, bvh, {.decimals = decimals});
    return 0;
  });
}
