// The canonical rig of a dancer's skeleton: roles found, End Site tips, synthesised tips and
// middles, the up axis and the units, and the conversions between file and rig motions.
#include "dancepro/motion/canonical_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/joint_map.hpp"

namespace dancepro::motion {
namespace {

// ℓ of the AIST++ skeleton per canonical bone (DESIGN §5.1 table), the proportions a synthesised
// joint takes.
constexpr std::array<double, kCanonicalJointCount> kAistppBoneLengths = {
    0,      2.2819, 6.3958, 7.3389, 2.0230, 2.2819, 6.3958, 7.3389, 2.0230, 1.9633, 1.9509,
    1.6357, 1.6842, 3.1977, 5.45,   3.45,   0.75,   3.1977, 5.45,   3.45,   0.75};

constexpr int kLeftToe = 4, kRightToe = 8, kSpine = 9, kSpine1 = 10, kNeck = 11, kHead = 12;

// The AIST++ toe bones in its body frame (x left, y up, z forward): forward and a little down,
// a little outward.
Eigen::Vector3d aistpp_toe_direction(int role) {
  const double outward = role == kLeftToe ? 0.2 : -0.2;
  return Eigen::Vector3d(outward, -0.5, 1.95).normalized();
}

// What the map found, before anything is added: per role a file joint, or the joint whose End
// Site plays it.
struct Roles {
  CanonicalJoints joint;
  CanonicalJoints end_site_of;
};

bool is_ancestor(const Skeleton& skeleton, int ancestor, int joint) {
  for (int j = skeleton.parents[joint]; j >= 0; j = skeleton.parents[j])
    if (j == ancestor) return true;
  return false;
}

// The map to use and what it finds; errors name the file and say how to write a map.
std::pair<JointMap, JointMapMatch> choose_map(const Skeleton& skeleton, const RigOptions& options,
                                              const std::string& source) {
  if (options.skeleton != "auto") {
    JointMap map = load_joint_map(options.skeleton);
    JointMapMatch match = match_joint_map(map, skeleton);
    return {std::move(map), std::move(match)};
  }
  if (auto best = best_joint_map(skeleton)) return std::move(*best);
  throw Error(source, no_preset_fits(skeleton));
}

Roles find_roles(const Skeleton& skeleton, const JointMap& map, const JointMapMatch& match,
                 const std::string& source) {
  for (const int c : match.misplaced) {
    throw Error(source, "canonical role '" + std::string(kCanonicalRoles[c]) +
                            "' is not below role '" + std::string(kCanonicalRoles[kCanonicalParents[c]]) +
                            "' in this skeleton (joint map " + map.source + "); fix the map (docs/skeletons.md)");
  }
  Roles roles{match.joints, match.end_sites};
  // One spine joint that carries the neck and the arms plays spine1; `spine` is then synthesised.
  if (roles.joint[kSpine1] < 0 && roles.joint[kSpine] >= 0) {
    bool carries = true;
    for (int c = 1; c < kCanonicalJointCount; ++c)
      if (kCanonicalParents[c] == kSpine1)
        carries = carries && roles.joint[c] >= 0 && is_ancestor(skeleton, roles.joint[kSpine], roles.joint[c]);
    if (carries) std::swap(roles.joint[kSpine], roles.joint[kSpine1]);
  }
  // A tip the map does not find may be the End Site of its parent role's joint.
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const int parent = kCanonicalParents[c];
    if (is_tip_role(c) && roles.joint[c] < 0 && roles.end_site_of[c] < 0 && roles.joint[parent] >= 0 &&
        skeleton.tip_end_site(roles.joint[parent]))
      roles.end_site_of[c] = roles.joint[parent];
  }
  std::vector<int> missing;
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const bool may_synthesise = is_tip_role(c) || c == kSpine || c == kNeck;
    if (roles.joint[c] < 0 && roles.end_site_of[c] < 0 && !may_synthesise) missing.push_back(c);
  }
  // A synthesised tip hangs below its parent role, a middle between its neighbours.
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    if (roles.joint[c] >= 0 || roles.end_site_of[c] >= 0) continue;
    if (c == kSpine && roles.joint[kSpine1] < 0) missing.push_back(c);
    if (c == kNeck && (roles.joint[kSpine1] < 0 || roles.joint[kHead] < 0)) missing.push_back(c);
    if (c == kHead && roles.joint[kNeck] < 0) missing.push_back(c);
  }
  if (!missing.empty()) {
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    std::string looked;
    for (const int c : missing)
      looked += (looked.empty() ? "" : "; ") + std::string(kCanonicalRoles[c]) + ": " + role_candidates_text(map, c);
    throw Error(source, "no joint for canonical role" + std::string(missing.size() > 1 ? "s " : " ") +
                            canonical_role_list(missing) + " (joint map " + map.source + " looks for " + looked +
                            "); write a joint map that names them (docs/skeletons.md) and pass --skeleton MAP.yaml");
  }
  return roles;
}

// Rotates `v` into the rest pose's body frame of the rig: x to the left hip, y up the spine,
// z forward (DESIGN §5.1: the AIST++ frame).
Eigen::Matrix3d body_frame(const std::vector<Eigen::Vector3d>& rest, const CanonicalJoints& canonical) {
  const Eigen::Vector3d left = (rest[canonical[1]] - rest[canonical[5]]).normalized();
  Eigen::Vector3d up = rest[canonical[kSpine1]] - rest[canonical[0]];
  up = (up - up.dot(left) * left).normalized();
  Eigen::Matrix3d frame;
  frame << left, up, left.cross(up);
  return frame;
}

Eigen::Vector3d axis_vector(const std::string& axis) {
  const bool negative = axis.size() == 2 && axis[0] == '-';
  const char name = axis.back();
  Eigen::Vector3d v = Eigen::Vector3d::Unit(name == 'x' ? 0 : name == 'y' ? 1 : 2);
  return negative ? Eigen::Vector3d(-v) : v;
}

bool is_axis_name(const std::string& axis) {
  static const std::array<std::string, 6> names = {"x", "y", "z", "-x", "-y", "-z"};
  return std::find(names.begin(), names.end(), axis) != names.end();
}

struct Unit {
  const char* name;
  double metres;
};
constexpr std::array<Unit, 5> kUnits = {{{"m", 1}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}}};
// An adult's thigh and shin together (the AIST++ skeleton: 13.73 units of about 6 cm).
constexpr double kNominalLegMetres = 0.82;

}  // namespace

const char* role_source_name(RoleSource source) {
  switch (source) {
    case RoleSource::Joint: return "joint";
    case RoleSource::EndSite: return "end site";
    case RoleSource::Synthesised: return "synthesised";
  }
  return "joint";
}

CanonicalRig make_rig(const Skeleton& skeleton, const RigOptions& options, const std::string& source) {
  const auto [map, match] = choose_map(skeleton, options, source);
  const Roles roles = find_roles(skeleton, map, match, source);
  CanonicalRig rig;
  rig.map_name = map.name;
  rig.map_source = map.source;
  rig.file_joint_count = skeleton.joint_count();

  // Middles: inserted on the bone above their child role's joint, at the AIST++ proportion.
  std::vector<int> middle_above(static_cast<std::size_t>(skeleton.joint_count()), -1);  // file joint → role
  if (roles.joint[kSpine] < 0 && roles.end_site_of[kSpine] < 0) middle_above[roles.joint[kSpine1]] = kSpine;
  if (roles.joint[kNeck] < 0 && roles.end_site_of[kNeck] < 0) middle_above[roles.joint[kHead]] = kNeck;

  std::vector<int> rig_index(static_cast<std::size_t>(skeleton.joint_count()), -1);
  Skeleton& s = rig.skeleton;
  const auto add = [&](const std::string& name, int parent, const Eigen::Vector3d& offset, int file) {
    s.names.push_back(name);
    s.parents.push_back(parent);
    s.offsets.push_back(offset);
    s.end_sites.push_back(file >= 0 ? skeleton.end_site(file) : std::nullopt);
    rig.file_joint.push_back(file);
    return s.joint_count() - 1;
  };
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j] < 0 ? -1 : rig_index[skeleton.parents[j]];
    const int role = middle_above[j];
    if (role < 0) {
      rig_index[j] = add(skeleton.names[j], parent, skeleton.offsets[j], j);
      continue;
    }
    const int child = role + 1;  // spine → spine1, neck → head
    const double f = kAistppBoneLengths[role] / (kAistppBoneLengths[role] + kAistppBoneLengths[child]);
    const int middle = add(std::string(kCanonicalRoles[role]) + ".synthesised", parent, f * skeleton.offsets[j], -1);
    rig.canonical[role] = middle;
    rig.sources[role] = RoleSource::Synthesised;
    rig.pass_through.push_back(middle);
    rig_index[j] = add(skeleton.names[j], middle, (1 - f) * skeleton.offsets[j], j);
  }
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    if (roles.joint[c] >= 0) {
      rig.canonical[c] = rig_index[roles.joint[c]];
      rig.sources[c] = RoleSource::Joint;
    }
  }
  // End Site tips.
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const int of = roles.end_site_of[c];
    if (roles.joint[c] >= 0 || of < 0) continue;
    rig.canonical[c] = add(skeleton.names[of] + ".end_site", rig_index[of], *skeleton.end_site(of), -1);
    rig.sources[c] = RoleSource::EndSite;
  }
  // Synthesised tips, scaled by the bones the rig has so far.
  std::vector<int> synthesised_tips;
  for (int c = 0; c < kCanonicalJointCount; ++c)
    if (is_tip_role(c) && roles.joint[c] < 0 && roles.end_site_of[c] < 0) synthesised_tips.push_back(c);
  if (!synthesised_tips.empty()) {
    const std::vector<Eigen::Vector3d> rest = rest_positions(s);
    double ratio_sum = 0;
    int ratio_count = 0;
    for (int c = 1; c < kCanonicalJointCount; ++c) {
      const bool have = std::find(synthesised_tips.begin(), synthesised_tips.end(), c) == synthesised_tips.end() &&
                        rig.sources[c] != RoleSource::Synthesised && rig.sources[kCanonicalParents[c]] != RoleSource::Synthesised;
      if (!have) continue;
      ratio_sum += (rest[rig.canonical[c]] - rest[rig.canonical[kCanonicalParents[c]]]).norm() / kAistppBoneLengths[c];
      ++ratio_count;
    }
    const double ratio = ratio_sum / ratio_count;
    const Eigen::Matrix3d frame = body_frame(rest, rig.canonical);
    for (const int c : synthesised_tips) {
      const int parent = rig.canonical[kCanonicalParents[c]];
      Eigen::Vector3d direction;
      if (c == kLeftToe || c == kRightToe) {
        direction = frame * aistpp_toe_direction(c);
      } else {
        // Hand tips and the head continue their parent bone.
        direction = (rest[parent] - rest[rig.canonical[kCanonicalParents[kCanonicalParents[c]]]]).normalized();
      }
      // The offset is in the parent's local frame, which is the rest pose's frame.
      rig.canonical[c] = add(std::string(kCanonicalRoles[c]) + ".synthesised", parent,
                             ratio * kAistppBoneLengths[c] * direction, -1);
      rig.sources[c] = RoleSource::Synthesised;
    }
  }
  // Every bone of the canonical tree must be a chain of the rig.
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    if (!is_ancestor(s, rig.canonical[kCanonicalParents[c]], rig.canonical[c]))
      throw Error(source, "canonical role '" + std::string(kCanonicalRoles[c]) + "' does not descend from role '" +
                              std::string(kCanonicalRoles[kCanonicalParents[c]]) + "' (joint map " + map.source + ")");
  }
  // And have length, else it has no direction: a map that puts two roles at one place.
  const BoneLengths lengths = canonical_bone_lengths(s, rig.canonical);
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    if (lengths[c] > 0) continue;
    const int parent = kCanonicalParents[c];
    throw Error(source, "canonical bone " + std::string(kCanonicalRoles[parent]) + " → " + std::string(kCanonicalRoles[c]) +
                            " (" + s.names[rig.canonical[parent]] + " → " + s.names[rig.canonical[c]] +
                            ") has no length in the rest pose (joint map " + map.source +
                            "); map one of them to another joint (docs/skeletons.md)");
  }
  return rig;
}

namespace {

// The facing half of frame_rig, once to_y_up is set: a turn about +y by a multiple of 90° (the
// facing detected from `hip_line`, the right hip → left hip vector summed over the dance in the
// file's world) or onto the given axis.
void frame_facing(CanonicalRig& rig, const Eigen::Vector3d& hip_line, const RigOptions& options,
                  const std::string& source) {
  // In the y-up world: the direction the dancer faces, or the given axis turned y-up.
  Eigen::Vector3d forward;
  if (options.facing == "auto") {
    const Eigen::Vector3d sum = (rig.to_y_up * hip_line).cross(Eigen::Vector3d::UnitY());
    // The nearest of ±x, ±z (none when the hips never point anywhere: no turn).
    const double heading = sum.x() == 0 && sum.z() == 0 ? 0 : std::atan2(sum.x(), sum.z());
    const double quarter = std::round(heading / (std::numbers::pi / 2)) * (std::numbers::pi / 2);
    forward = Eigen::Vector3d(std::round(std::sin(quarter)), 0, std::round(std::cos(quarter)));
    rig.facing_detected = true;
  } else {
    if (!is_axis_name(options.facing))
      throw Error("--facing: expected auto, x, y, z, -x, -y or -z, got '" + options.facing + "'");
    forward = rig.to_y_up * axis_vector(options.facing);
    if (std::abs(forward.y()) > 0.5)
      throw Error(source, "--facing " + options.facing + " is the up axis (" + rig.up_axis +
                              ") or its opposite: the dancer faces a horizontal axis");
    rig.facing_detected = false;
  }
  if (forward != Eigen::Vector3d::UnitZ())
    rig.facing_turn = Eigen::AngleAxisd(-std::atan2(forward.x(), forward.z()), Eigen::Vector3d::UnitY());
  // The file's axis that turns into that direction.
  const Eigen::Vector3d in_file = rig.to_y_up.conjugate() * forward;
  Eigen::Index axis = 0;
  in_file.cwiseAbs().maxCoeff(&axis);
  rig.facing_axis = std::string(in_file[axis] < 0 ? "-" : "") + "xyz"[axis];
}

}  // namespace

void frame_rig(CanonicalRig& rig, const Motion& file_motion, const RigOptions& options, const std::string& source) {
  rig.to_y_up = Eigen::Quaterniond::Identity();
  rig.facing_turn = Eigen::Quaterniond::Identity();
  // What the detection needs from the dance, summed over its frames in the file's world (one FK
  // pass for both): the upward direction (feet to spine1) and the hip line (right hip to left).
  Eigen::Vector3d upward = Eigen::Vector3d::Zero(), hip_line = Eigen::Vector3d::Zero();
  if (options.up == "auto" || options.facing == "auto") {
    const Motion motion = to_rig_motion(rig, file_motion);
    const std::vector<Eigen::Vector3d> p = global_positions(motion);
    const int n = motion.joint_count();
    for (int t = 0; t < motion.frames; ++t) {
      const Eigen::Vector3d* frame = p.data() + static_cast<std::size_t>(t) * n;
      upward += frame[rig.canonical[kSpine1]] - 0.5 * (frame[rig.canonical[3]] + frame[rig.canonical[7]]);
      hip_line += frame[rig.canonical[1]] - frame[rig.canonical[5]];
    }
  }
  if (options.up == "auto") {
    Eigen::Index axis = 0;
    if (!(upward.cwiseAbs().maxCoeff(&axis) >= std::cos(std::numbers::pi / 4) * upward.norm()) || upward.norm() == 0)
      throw Error(source, "cannot tell the up axis from the dance (the body is not mostly upright along an axis); pass --up");
    rig.up_axis = std::string(upward[axis] < 0 ? "-" : "") + "xyz"[axis];
    rig.up_detected = true;
  } else {
    if (!is_axis_name(options.up)) throw Error("--up: expected auto, x, y, z, -x, -y or -z, got '" + options.up + "'");
    rig.up_axis = options.up;
    rig.up_detected = false;
  }
  rig.to_y_up = Eigen::Quaterniond::FromTwoVectors(axis_vector(rig.up_axis), Eigen::Vector3d::UnitY());
  frame_facing(rig, hip_line, options, source);

  const BoneLengths lengths = canonical_bone_lengths(rig.skeleton, rig.canonical);
  rig.leg_length = lengths[2] + lengths[3];
  if (!(rig.leg_length > 0)) throw Error(source, "the left leg has no length in the rest pose");
  rig.scale = rig.leg_length / kAistppLegLength;
  if (options.units == "auto") {
    rig.metres_per_unit = kNominalLegMetres / rig.leg_length;
    rig.units.clear();
    for (const Unit& unit : kUnits)
      if (rig.metres_per_unit / unit.metres > 2.0 / 3 && rig.metres_per_unit / unit.metres < 1.5) {
        rig.units = unit.name;
        rig.metres_per_unit = unit.metres;
      }
    rig.units_detected = true;
  } else {
    const auto unit = std::find_if(kUnits.begin(), kUnits.end(), [&](const Unit& u) { return options.units == u.name; });
    if (unit == kUnits.end()) throw Error("--units: expected auto, m, cm, mm, in or ft, got '" + options.units + "'");
    rig.units = unit->name;
    rig.metres_per_unit = unit->metres;
    rig.units_detected = false;
  }
}

Motion to_rig_motion(const CanonicalRig& rig, const Motion& file_motion) {
  if (file_motion.joint_count() != rig.file_joint_count)
    throw Error("to_rig_motion: the motion has " + std::to_string(file_motion.joint_count()) + " joints, the rig's file " +
                std::to_string(rig.file_joint_count));
  Motion out;
  out.skeleton = rig.skeleton;
  out.fps = file_motion.fps;
  out.frames = file_motion.frames;
  const int n = rig.skeleton.joint_count();
  out.rotations.resize(static_cast<std::size_t>(out.frames) * n);
  out.root_positions.resize(static_cast<std::size_t>(out.frames));
  // Each rig joint carries a share of one file joint's bone (its translation): a file joint its
  // own, a synthesised middle and the joint below it the parts make_rig cut that bone into; the
  // added tips (carried −1) their rig offsets.
  std::vector<int> carried(rig.file_joint);
  std::vector<double> share(static_cast<std::size_t>(n), 1.0);
  for (const int middle : rig.pass_through) {
    for (int j = 0; j < n; ++j) {
      if (rig.skeleton.parents[j] != middle) continue;
      const double above = rig.skeleton.offsets[middle].norm(), below = rig.skeleton.offsets[j].norm();
      carried[middle] = rig.file_joint[j];
      share[middle] = above + below > 0 ? above / (above + below) : 0.5;
      share[j] = 1 - share[middle];
    }
  }
  if (!file_motion.translations.empty()) out.translations.resize(out.rotations.size());
  const Eigen::Quaterniond to_canonical = rig.to_canonical();
  for (int t = 0; t < out.frames; ++t) {
    for (int j = 0; j < n; ++j) {
      const int f = rig.file_joint[j];
      out.rotation(t, j) = f < 0 ? Eigen::Quaterniond::Identity() : file_motion.rotation(t, f);
    }
    for (int j = 0; !out.translations.empty() && j < n; ++j) {
      const int f = carried[j];
      out.translations[out.index(t, j)] = f < 0 ? rig.skeleton.offsets[j] : share[j] * file_motion.offsets(t)[f];
    }
    // The root is joint 0 of both (nothing is inserted above it): turning it turns the world.
    out.rotation(t, 0) = to_canonical * out.rotation(t, 0);
    out.root_positions[t] = to_canonical * file_motion.root_positions[t];
  }
  return out;
}

Motion from_rig_motion(const CanonicalRig& rig, const Motion& rig_motion) {
  if (rig_motion.joint_count() != rig.skeleton.joint_count())
    throw Error("from_rig_motion: the motion is not of this rig");
  Motion out;
  out.skeleton.names.resize(rig.file_joint_count);
  out.skeleton.parents.resize(rig.file_joint_count);
  out.skeleton.offsets.resize(rig.file_joint_count);
  out.skeleton.end_sites.resize(rig.file_joint_count);
  // The file's skeleton: its joints with their file offsets (a joint below a synthesised middle
  // has its whole offset back) and parents.
  for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
    const int f = rig.file_joint[j];
    if (f < 0) continue;
    out.skeleton.names[f] = rig.skeleton.names[j];
    out.skeleton.end_sites[f] = rig.skeleton.end_site(j);
    int parent = rig.skeleton.parents[j];
    Eigen::Vector3d offset = rig.skeleton.offsets[j];
    while (parent >= 0 && rig.file_joint[parent] < 0) {
      offset += rig.skeleton.offsets[parent];
      parent = rig.skeleton.parents[parent];
    }
    out.skeleton.parents[f] = parent < 0 ? -1 : rig.file_joint[parent];
    out.skeleton.offsets[f] = offset;
  }
  out.fps = rig_motion.fps;
  out.frames = rig_motion.frames;
  out.rotations.resize(static_cast<std::size_t>(out.frames) * rig.file_joint_count);
  out.root_positions.resize(static_cast<std::size_t>(out.frames));
  if (!rig_motion.translations.empty()) out.translations.resize(out.rotations.size());
  const Eigen::Quaterniond to_file = rig.to_canonical().conjugate();
  for (int t = 0; t < out.frames; ++t) {
    for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
      const int f = rig.file_joint[j];
      if (f < 0) continue;
      out.rotation(t, f) = rig_motion.rotation(t, j);
      if (out.translations.empty()) continue;
      // As for the offsets above: a joint below a synthesised middle has its whole bone back.
      Eigen::Vector3d translation = rig_motion.offsets(t)[j];
      for (int parent = rig.skeleton.parents[j]; parent >= 0 && rig.file_joint[parent] < 0;
           parent = rig.skeleton.parents[parent])
        translation += rig_motion.offsets(t)[parent];
      out.translations[out.index(t, f)] = translation;
    }
    out.rotation(t, 0) = to_file * out.rotation(t, 0);
    out.root_positions[t] = to_file * rig_motion.root_positions[t];
  }
  return out;
}

std::vector<std::string> CanonicalRig::assumptions() const {
  std::vector<std::string> notes;
  const auto name_of = [&](int j) { return skeleton.names[static_cast<std::size_t>(j)]; };
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const std::string role(kCanonicalRoles[c]);
    const int j = canonical[c];
    const int parent = skeleton.parents[j];
    switch (sources[c]) {
      case RoleSource::Joint: break;
      case RoleSource::EndSite: notes.push_back(role + ": the End Site of " + name_of(parent)); break;
      case RoleSource::Synthesised: {
        const bool middle = std::find(pass_through.begin(), pass_through.end(), j) != pass_through.end();
        char length[32];
        std::snprintf(length, sizeof length, "%.3g", skeleton.offsets[j].norm());
        notes.push_back(middle ? role + ": synthesised between " + name_of(parent) + " and " + name_of(canonical[c + 1])
                               : role + ": synthesised below " + name_of(parent) + " (length " + length + ")");
        break;
      }
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "up axis %s (%s)", up_axis.c_str(), up_detected ? "detected" : "given");
  notes.emplace_back(text);
  std::snprintf(text, sizeof text, "facing %s (%s)%s", facing_axis.c_str(), facing_detected ? "detected" : "given",
                facing_turn.coeffs() == Eigen::Quaterniond::Identity().coeffs() ? "" : ": turned to face +z for the networks");
  notes.emplace_back(text);
  if (units.empty())
    std::snprintf(text, sizeof text, "units: about %.3g cm per unit (estimated from the leg length %.4g)", 100 * metres_per_unit, leg_length);
  else
    std::snprintf(text, sizeof text, "units: %s (%s; leg length %.4g)", units.c_str(),
                  units_detected ? "detected from the leg length" : "given", leg_length);
  notes.emplace_back(text);
  return notes;
}

}  // namespace dancepro::motion
