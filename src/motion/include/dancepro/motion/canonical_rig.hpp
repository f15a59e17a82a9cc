// A dancer's skeleton as the networks need it (DESIGN §4.2, §4.3): the 21 canonical joints found
// in it, supplied where it lacks them, and the frame of the file (its up axis and units) — with
// the way back, so that whatever is computed on the canonical form is written on the file's own
// joints.
//
// Files come as they come: a 19-joint skeleton whose hands and feet end in End Sites, a
// Human3.6M skeleton without toes or hand tips, SMPL with three spine joints, a Z-up file in
// metres. The rig is the file's skeleton with a few joints added, each with a fixed identity
// rotation, so that FK of the file's rotations is unchanged and every role has a joint:
//  * End Site tips: a tip role (toe, head, hand tip) that the map names as an End Site, or whose
//    parent role's joint ends in an End Site while the map finds no joint for it, becomes a joint
//    at that End Site;
//  * synthesised tips: a tip role with no End Site either is a joint below its parent role's joint,
//    with the length of the AIST++ bone scaled to this skeleton (the mean ratio of its bone lengths
//    to AIST++'s over the roles it has) along, for the hand tips and the head, the direction of the
//    parent bone in the rest pose, and for the toes the AIST++ toe direction (forward and a little
//    down) in the rest pose's body frame (left from the right to the left hip, up from the hips to
//    spine1);
//  * synthesised middles: `spine` (between hips and spine1) and `neck` (between spine1 and the
//    head) may be missing — one spine joint instead of two, a head straight on the chest. The
//    missing joint is inserted on the bone above its canonical child at the AIST++ proportion, and
//    it has no rotation of its own: writing back, the bone from its parent role to its child role
//    is aimed as one (rotations_from_directions.hpp's pass-through joints). When the one spine
//    joint carries the neck and the arms, it plays spine1 and `spine` is the synthesised one.
// Every other role must be a joint; the error names the missing roles and how to write a map.
//
// The networks see a y-up world with the dancer facing +z, as AIST++'s dancers do: the rig's
// motions are the file's turned so that its up axis (detected from the dance or given) is +y and
// the horizontal axis the dancer faces most (the mean of left hip → right hip × up over the dance,
// snapped to the nearest axis, or given) is +z — the networks' inputs are not invariant to a turn
// about the vertical, and a dancer facing +x loses a third of the enhancement (docs/skeletons.md
// §3). An AIST++ dance faces +z within 45° and is not turned. The units (detected from the leg
// length or given) only scale what is measured in them (foot contact thresholds, reports) —
// directions and the networks' inputs do not depend on them.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::motion {

enum class RoleSource : std::uint8_t {
  Joint,        // a joint of the file
  EndSite,      // the End Site of the parent role's joint
  Synthesised,  // added by the rig (see above)
};
// "joint", "end site", "synthesised".
const char* role_source_name(RoleSource source);

struct RigOptions {
  // A joint-map preset ("aistpp", "cmu", …), the path of a YAML map, or "auto": the preset that
  // finds the most roles (joint_map.hpp, best_joint_map).
  std::string skeleton = "auto";
  // "auto" (from the dance: the mean direction from the feet to spine1, snapped to the nearest
  // axis) or the file's up axis: x, y, z, -x, -y, -z.
  std::string up = "auto";
  // "auto" (from the leg length, assuming a 0.82 m leg: named when it is near m, cm, mm, in or
  // ft) or the file's unit: m, cm, mm, in, ft.
  std::string units = "auto";
  // "auto" (from the dance, as above) or the file's axis the dancer faces: x, y, z, -x, -y, -z,
  // perpendicular to the up axis.
  std::string facing = "auto";
};

struct CanonicalRig {
  Skeleton skeleton;                    // the file's joints in file order, with the added ones
  std::vector<int> file_joint;          // per rig joint: its index in the file, −1 if added
  int file_joint_count = 0;
  CanonicalJoints canonical{};          // rig joint per role
  std::array<RoleSource, kCanonicalJointCount> sources{};
  std::vector<int> pass_through;        // rig joints of synthesised middles (no rotation of their own)
  std::string map_name, map_source;     // the joint map used

  // The file's frame, once frame_rig has looked at a dance (or taken the options).
  std::string up_axis = "y";            // x, y, z, -x, -y, -z
  bool up_detected = false;
  Eigen::Quaterniond to_y_up = Eigen::Quaterniond::Identity();  // file world → y-up world
  std::string facing_axis = "z";        // the file's axis the dancer faces
  bool facing_detected = false;
  Eigen::Quaterniond facing_turn = Eigen::Quaterniond::Identity();  // y-up world → facing +z (about y)
  // File world → canonical world: up to +y, then facing to +z.
  Eigen::Quaterniond to_canonical() const { return facing_turn * to_y_up; }
  double leg_length = 0;                // thigh + shin of the left leg, file units
  double scale = 1;                     // leg_length / AIST++'s (13.73 units)
  double metres_per_unit = 0;
  std::string units;                    // m, cm, mm, in, ft, or "" (none is near)
  bool units_detected = false;

  // Roles the file does not have as joints, for reports: "left_toe: End Site of LeftAnkle".
  std::vector<std::string> assumptions() const;
};

// The roles of `skeleton` (skeleton_from_bvh, End Sites included) under options.skeleton, with
// the joints added as above. `source` names the file in errors: a skeleton the map cannot fit
// gives "a.bvh: no joint for canonical roles left_hand, right_hand (joint map …); write a map:
// docs/skeletons.md" or names the misplaced role.
CanonicalRig make_rig(const Skeleton& skeleton, const RigOptions& options, const std::string& source);

// Sets the rig's up axis, facing and units from options.up / .facing / .units, detecting what is
// "auto" from `file_motion` (a motion of the file's skeleton). Throws dancepro::Error naming
// `source` when the up axis cannot be told (no axis within 45° of the mean upward direction; pass
// --up) or a given facing is not horizontal.
void frame_rig(CanonicalRig& rig, const Motion& file_motion, const RigOptions& options,
               const std::string& source);

// A motion of the file's skeleton as a motion of the rig (added joints at identity), turned into
// the canonical world (to_canonical).
Motion to_rig_motion(const CanonicalRig& rig, const Motion& file_motion);
// And back: the added joints dropped, turned into the file's frame.
Motion from_rig_motion(const CanonicalRig& rig, const Motion& rig_motion);

// The AIST++ length of the thigh plus the shin (DESIGN §5.1 table), the rig's unit of scale.
inline constexpr double kAistppLegLength = 6.3958 + 7.3389;

}  // namespace dancepro::motion
