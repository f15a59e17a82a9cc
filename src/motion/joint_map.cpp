// Joint maps: the YAML reader, the presets, and matching a map against a skeleton.
#include "dancepro/motion/joint_map.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/skeleton.hpp"

#ifndef DANCEPRO_SKELETON_PRESET_DIR
#error "DANCEPRO_SKELETON_PRESET_DIR must name configs/skeletons (src/motion/CMakeLists.txt)"
#endif

namespace dancepro::motion {
namespace {

long line_of(const YAML::Node& node) { return node.Mark().line + 1; }

// The names of one role: a joint name, an End Site `{end_site: JOINT}`, or a list of them.
void read_role(const YAML::Node& value, const std::string& source, int role, JointMap& map) {
  const std::string role_name(kCanonicalRoles[role]);
  auto& joints = map.candidates[role];
  auto& end_sites = map.end_site_candidates[role];
  const auto read_one = [&](const YAML::Node& item) {
    if (item.IsScalar()) {
      joints.push_back(item.as<std::string>());
      if (joints.back().empty()) throw Error(source, line_of(item), "role '" + role_name + "': empty joint name");
      return;
    }
    if (item.IsMap() && item.size() == 1 && item["end_site"] && item["end_site"].IsScalar()) {
      if (!is_tip_role(role))
        throw Error(source, line_of(item),
                    "role '" + role_name + "' is not a tip (toe, head, hand tip): it cannot be an End Site");
      end_sites.push_back(item["end_site"].as<std::string>());
      if (end_sites.back().empty()) throw Error(source, line_of(item), "role '" + role_name + "': empty joint name");
      return;
    }
    throw Error(source, line_of(item),
                "role '" + role_name + "': expected a joint name or {end_site: JOINT}");
  };
  if (value.IsSequence()) {
    for (const YAML::Node& item : value) read_one(item);
  } else if (!value.IsNull()) {
    read_one(value);
  }
  if (joints.empty() && end_sites.empty())
    throw Error(source, line_of(value), "role '" + role_name + "': expected a joint name or a list of them");
}

void read_joints(const YAML::Node& joints, JointMap& map) {
  if (!joints.IsMap()) throw Error(map.source, line_of(joints), "'joints' must be a map of roles");
  std::array<bool, kCanonicalJointCount> seen{};
  for (const auto& entry : joints) {
    const auto role = entry.first.as<std::string>();
    const int c = canonical_role_index(role);
    if (c < 0)
      throw Error(map.source, line_of(entry.first), "unknown canonical role '" + role + "'");
    if (seen[c]) throw Error(map.source, line_of(entry.first), "role '" + role + "' given twice");
    seen[c] = true;
    read_role(entry.second, map.source, c, map);
  }
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    if (!seen[c]) {
      throw Error(map.source, line_of(joints),
                  "'joints' lacks canonical role '" + std::string(kCanonicalRoles[c]) + "'");
    }
  }
}

std::string_view without_namespace(std::string_view name) {
  const auto colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

bool same_name_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// The first of `wanted` that the skeleton has, compared exactly, else ignoring case (exporters
// disagree on "LeftUpLeg" and "leftUpLeg"); `accept` filters the joints that may answer.
int find_named(const JointMap& map, const Skeleton& skeleton, const std::vector<std::string>& wanted,
               const auto& accept) {
  for (const bool exact : {true, false}) {
    for (const std::string& name : wanted) {
      for (int j = 0; j < skeleton.joint_count(); ++j) {
        const std::string_view have = map.ignore_namespace ? without_namespace(skeleton.names[j]) : skeleton.names[j];
        if ((exact ? have == name : same_name_ignoring_case(have, name)) && accept(j)) return j;
      }
    }
  }
  return -1;
}

int find_joint(const JointMap& map, const Skeleton& skeleton, int role) {
  return find_named(map, skeleton, map.candidates[role], [](int) { return true; });
}

int find_end_site(const JointMap& map, const Skeleton& skeleton, int role) {
  return find_named(map, skeleton, map.end_site_candidates[role],
                    [&](int j) { return skeleton.tip_end_site(j).has_value(); });
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? " or " : "") + names[i];
  return out;
}

}  // namespace

JointMap parse_joint_map(std::string_view yaml_text, const std::string& source) {
  JointMap map;
  map.source = source;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw Error(source, e.mark.line + 1, e.msg);
  }
  if (!root.IsMap()) throw Error(source, "a joint map must be a YAML map with 'joints'");
  try {
    bool have_joints = false;
    for (const auto& entry : root) {
      const auto key = entry.first.as<std::string>();
      if (key == "name") {
        map.name = entry.second.as<std::string>();
      } else if (key == "ignore_namespace") {
        map.ignore_namespace = entry.second.as<bool>();
      } else if (key == "joints") {
        read_joints(entry.second, map);
        have_joints = true;
      } else {
        throw Error(source, line_of(entry.first), "unknown key '" + key + "'");
      }
    }
    if (!have_joints) throw Error(source, "a joint map needs 'joints'");
  } catch (const YAML::BadConversion& e) {
    throw Error(source, e.mark.line + 1, e.msg);
  }
  return map;
}

JointMap read_joint_map(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the joint map");
  std::ostringstream text;
  text << in.rdbuf();
  JointMap map = parse_joint_map(text.str(), path.string());
  if (map.name.empty()) map.name = path.stem().string();
  return map;
}

std::filesystem::path joint_map_preset_dir() { return DANCEPRO_SKELETON_PRESET_DIR; }

std::vector<std::string> joint_map_presets() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(joint_map_preset_dir(), ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string joint_map_preset_list() {
  std::string list;
  for (const std::string& name : joint_map_presets()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

JointMap load_joint_map(std::string_view preset_or_path) {
  const std::filesystem::path given(preset_or_path);
  if (given.has_extension() || given.has_parent_path()) return read_joint_map(given);
  const auto preset = joint_map_preset_dir() / (std::string(preset_or_path) + ".yaml");
  if (!std::filesystem::exists(preset)) {
    throw Error("no joint map preset '" + std::string(preset_or_path) + "' in " +
                joint_map_preset_dir().string() + " (presets: " + joint_map_preset_list() + ")");
  }
  return read_joint_map(preset);
}

std::vector<int> JointMapMatch::missing() const {
  std::vector<int> roles;
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    if (joints[c] < 0 && end_sites[c] < 0) roles.push_back(c);
  }
  return roles;
}

bool JointMapMatch::complete() const { return missing().empty() && misplaced.empty(); }

JointMapMatch match_joint_map(const JointMap& map, const Skeleton& skeleton) {
  JointMapMatch match;
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    match.joints[c] = find_joint(map, skeleton, c);
    match.end_sites[c] = match.joints[c] < 0 ? find_end_site(map, skeleton, c) : -1;
  }
  // role_of[j]: the role that joint j plays, or −1.
  std::vector<int> role_of(static_cast<std::size_t>(skeleton.joint_count()), -1);
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const int j = match.joints[c];
    if (j < 0) continue;
    if (role_of[j] >= 0) {
      match.misplaced.push_back(c);  // one joint cannot play two roles
    } else {
      role_of[j] = c;
    }
  }
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    const int parent_joint = match.joints[kCanonicalParents[c]];
    // An End Site is the tip of its own joint, which must play the parent role.
    if (match.end_sites[c] >= 0 && parent_joint >= 0 && match.end_sites[c] != parent_joint)
      match.misplaced.push_back(c);
    const int j = match.joints[c];
    if (j < 0 || parent_joint < 0 || role_of[j] != c) continue;
    int up = skeleton.parents[j];
    while (up >= 0 && role_of[up] < 0) up = skeleton.parents[up];
    if (up != parent_joint) match.misplaced.push_back(c);
  }
  std::sort(match.misplaced.begin(), match.misplaced.end());
  match.misplaced.erase(std::unique(match.misplaced.begin(), match.misplaced.end()),
                        match.misplaced.end());
  return match;
}

std::string role_candidates_text(const JointMap& map, int role) {
  std::vector<std::string> names = map.candidates[role];
  for (const std::string& joint : map.end_site_candidates[role]) names.push_back("End Site of " + joint);
  return joined(names);
}

CanonicalJoints resolve_canonical_joints(const JointMap& map, const Skeleton& skeleton,
                                         const std::string& skeleton_source) {
  const JointMapMatch match = match_joint_map(map, skeleton);
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    if (match.joints[c] >= 0) continue;
    throw Error(skeleton_source, "no joint for canonical role '" + std::string(kCanonicalRoles[c]) +
                                     "' (joint map " + map.source + " looks for " +
                                     role_candidates_text(map, c) + ")");
  }
  for (const int c : match.misplaced) {
    const int p = kCanonicalParents[c];
    throw Error(skeleton_source,
                "canonical role '" + std::string(kCanonicalRoles[c]) + "' (joint " +
                    skeleton.names[match.joints[c]] + ") must descend from role '" +
                    std::string(kCanonicalRoles[p]) + "' (joint " +
                    skeleton.names[match.joints[p]] +
                    ") with no other mapped joint between them (joint map " + map.source + ")");
  }
  return match.joints;
}

std::optional<JointMap> detect_joint_map(const Skeleton& skeleton) {
  for (const std::string& name : joint_map_presets()) {
    JointMap map = load_joint_map(name);
    if (match_joint_map(map, skeleton).complete()) return map;
  }
  return std::nullopt;
}

std::string no_preset_fits(const Skeleton& skeleton) {
  std::string closest;
  JointMapMatch closest_match;
  int most = 0;
  for (const std::string& name : joint_map_presets()) {
    JointMapMatch match = match_joint_map(load_joint_map(name), skeleton);
    const int found = kCanonicalJointCount - static_cast<int>(match.missing().size());
    if (found <= most) continue;
    most = found;
    closest = name;
    closest_match = std::move(match);
  }
  std::string text = "no skeleton preset (" + joint_map_preset_list() + ") finds the canonical joints of this skeleton";
  if (most > 0) {
    const std::vector<int> missing = closest_match.missing();
    text += ": the closest, " + closest + ", finds " + std::to_string(most) + " of the " +
            std::to_string(kCanonicalJointCount) + " roles";
    if (!missing.empty()) text += " (none for " + canonical_role_list(missing) + ")";
    if (!closest_match.misplaced.empty())
      text += ", " + std::to_string(closest_match.misplaced.size()) + " of them out of place";
  }
  return text + "; write a joint map for it (docs/skeletons.md) and pass it with --skeleton MAP.yaml";
}

std::optional<std::pair<JointMap, JointMapMatch>> best_joint_map(const Skeleton& skeleton) {
  std::optional<std::pair<JointMap, JointMapMatch>> best;
  std::size_t best_found = 0;
  for (const std::string& name : joint_map_presets()) {
    JointMap map = load_joint_map(name);
    JointMapMatch match = match_joint_map(map, skeleton);
    const std::size_t found = kCanonicalJointCount - match.missing().size();
    if (!match.misplaced.empty() || 2 * found < kCanonicalJointCount || found <= best_found) continue;
    best_found = found;
    best.emplace(std::move(map), std::move(match));
  }
  return best;
}

}  // namespace dancepro::motion
