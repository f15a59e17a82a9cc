#include "support/dancer_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/resample.hpp"
#include "dancepro/motion/rotations.hpp"
#include "support/test_paths.hpp"

namespace dancepro::test {
namespace {

using motion::BvhFile;
using motion::BvhJoint;
using motion::ChannelType;
using motion::Motion;

// Rotation channels of `order` ("ZXY") after the joint's position channels.
std::vector<ChannelType> channels_in_order(const BvhJoint& joint, const std::string& order) {
  std::vector<ChannelType> out;
  for (const ChannelType c : joint.channels)
    if (!motion::is_rotation(c)) out.push_back(c);
  for (const char axis : order)
    out.push_back(axis == 'X' ? ChannelType::Xrotation : axis == 'Y' ? ChannelType::Yrotation : ChannelType::Zrotation);
  return out;
}

}  // namespace

SharedDance val_dance(int index) {
  std::ifstream split(shared_dir() / "data/aistpp/splits/val.txt");
  std::string name;
  for (int i = 0; i <= index; ++i) std::getline(split, name);
  const auto fields = name.substr(0, name.rfind('_'));
  const std::string song = fields.substr(fields.rfind('_') + 1);
  return {name, shared_dir() / "data/aistpp/bvh" / (name + ".bvh"), shared_dir() / "data/aistpp/music" / (song + ".mp3")};
}

BvhFile renamed(BvhFile bvh, const std::map<std::string, std::string>& names) {
  for (BvhJoint& joint : bvh.joints)
    if (const auto it = names.find(joint.name); it != names.end()) joint.name = it->second;
  return bvh;
}

BvhFile keep_joints(const BvhFile& bvh, const std::vector<std::string>& keep, bool end_sites) {
  const Motion m = motion::motion_from_bvh(bvh);
  const int n = m.joint_count();
  std::vector<int> kept_index(static_cast<std::size_t>(n), -1);
  BvhFile layout;
  layout.frame_time = bvh.frame_time;
  std::vector<int> old_of_new;
  for (int j = 0; j < n; ++j) {
    if (std::find(keep.begin(), keep.end(), bvh.joints[j].name) == keep.end()) continue;
    int parent = bvh.joints[j].parent;
    while (parent >= 0 && kept_index[parent] < 0) parent = bvh.joints[parent].parent;
    kept_index[j] = static_cast<int>(old_of_new.size());
    old_of_new.push_back(j);
    BvhJoint joint = bvh.joints[j];
    joint.parent = parent < 0 ? -1 : kept_index[parent];
    if (!end_sites) joint.end_site.reset();
    layout.joints.push_back(joint);
  }
  // Rest offsets from the new parents; End Sites for dropped joints below kept ones.
  const std::vector<Eigen::Vector3d> rest = motion::rest_positions(m.skeleton);
  for (std::size_t k = 0; k < old_of_new.size(); ++k) {
    const int j = old_of_new[k];
    if (layout.joints[k].parent >= 0) layout.joints[k].offset = rest[j] - rest[old_of_new[layout.joints[k].parent]];
  }
  if (end_sites) {
    for (int j = 0; j < n; ++j) {
      if (kept_index[j] >= 0 || bvh.joints[j].parent < 0 || kept_index[bvh.joints[j].parent] < 0) continue;
      BvhJoint& owner = layout.joints[kept_index[bvh.joints[j].parent]];
      if (!owner.end_site) owner.end_site = rest[j] - rest[bvh.joints[j].parent];
    }
  }
  // Each kept joint keeps its global rotation: local = G_parent⁻¹ · G_joint.
  Motion out;
  out.skeleton = motion::skeleton_from_bvh(layout);
  out.fps = m.fps;
  out.frames = m.frames;
  out.root_positions = m.root_positions;
  out.rotations.resize(static_cast<std::size_t>(m.frames) * old_of_new.size());
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(n));
  std::vector<Eigen::Quaterniond> global(static_cast<std::size_t>(n));
  for (int t = 0; t < m.frames; ++t) {
    motion::forward_kinematics(m, t, positions, global);
    for (std::size_t k = 0; k < old_of_new.size(); ++k) {
      const int parent = layout.joints[k].parent;
      const Eigen::Quaterniond parent_global = parent < 0 ? Eigen::Quaterniond::Identity() : global[old_of_new[parent]];
      out.rotation(t, static_cast<int>(k)) = parent_global.conjugate() * global[old_of_new[k]];
    }
  }
  return motion::bvh_from_motion(out, layout);
}

BvhFile with_rotation_order(const BvhFile& bvh, const std::string& order) {
  BvhFile layout = bvh;
  for (BvhJoint& joint : layout.joints) joint.channels = channels_in_order(joint, order);
  return motion::bvh_from_motion(motion::motion_from_bvh(bvh), layout);
}

BvhFile z_up(const BvhFile& bvh) {
  // R_x(+90°) takes +y to +z. Conjugating every local rotation by it and turning every offset
  // turns the whole figure: G'_j = R G_j R⁻¹, p'_j = R p_j.
  const Eigen::Quaterniond r(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  Motion m = motion::motion_from_bvh(bvh);
  BvhFile layout = bvh;
  for (BvhJoint& joint : layout.joints) {
    joint.offset = r * joint.offset;
    if (joint.end_site) joint.end_site = r * *joint.end_site;
  }
  for (auto& q : m.rotations) q = r * q * r.conjugate();
  for (auto& p : m.root_positions) p = r * p;
  m.skeleton = motion::skeleton_from_bvh(layout);
  return motion::bvh_from_motion(m, layout);
}

BvhFile turned(const BvhFile& bvh, double degrees) {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(degrees * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
  Motion m = motion::motion_from_bvh(bvh);
  for (int t = 0; t < m.frames; ++t) {
    m.rotation(t, 0) = r * m.rotation(t, 0);
    m.root_positions[t] = r * m.root_positions[t];
  }
  return motion::bvh_from_motion(m, bvh);
}

BvhFile scaled(BvhFile bvh, double factor) {
  for (BvhJoint& joint : bvh.joints) {
    joint.offset *= factor;
    if (joint.end_site) *joint.end_site *= factor;
  }
  const int width = bvh.channel_count();
  for (std::int64_t t = 0; t < bvh.frame_count; ++t)
    for (int j = 0; j < bvh.joint_count(); ++j)
      for (std::size_t c = 0; c < bvh.joints[j].channels.size(); ++c)
        if (!motion::is_rotation(bvh.joints[j].channels[c]))
          bvh.values[static_cast<std::size_t>(t) * width + bvh.channel_offset(j) + c] *= factor;
  return bvh;
}

BvhFile at_rate(const BvhFile& bvh, double fps) {
  BvhFile out = motion::bvh_from_motion(motion::resample(motion::motion_from_bvh(bvh), fps), bvh);
  out.frame_time = 1 / fps;
  return out;
}

BvhFile rest_along_x(const BvhFile& bvh) {
  const Motion m = motion::motion_from_bvh(bvh);
  const int n = m.joint_count();
  std::vector<Eigen::Quaterniond> turn(static_cast<std::size_t>(n), Eigen::Quaterniond::Identity());
  for (int j = n - 1; j >= 0; --j) {
    Eigen::Vector3d bone = bvh.joints[j].end_site.value_or(Eigen::Vector3d::Zero());
    for (int c = n - 1; c > j; --c)  // the first child wins: the lowest index, visited last
      if (bvh.joints[c].parent == j) bone = bvh.joints[c].offset;
    if (bone.squaredNorm() > 0) turn[j] = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), bone);
  }
  BvhFile layout = bvh;
  for (int j = 0; j < n; ++j) {
    const int parent = bvh.joints[j].parent;
    if (parent >= 0) layout.joints[j].offset = turn[parent].conjugate() * bvh.joints[j].offset;
    if (bvh.joints[j].end_site) layout.joints[j].end_site = turn[j].conjugate() * *bvh.joints[j].end_site;
  }
  Motion out = m;
  out.skeleton = motion::skeleton_from_bvh(layout);
  for (int t = 0; t < m.frames; ++t)
    for (int j = 0; j < n; ++j) {
      const int parent = bvh.joints[j].parent;
      const Eigen::Quaterniond above = parent < 0 ? Eigen::Quaterniond::Identity() : turn[parent].conjugate();
      out.rotation(t, j) = above * m.rotation(t, j) * turn[j];
    }
  return motion::bvh_from_motion(out, layout);
}

BvhFile with_reference_root(const BvhFile& bvh, const std::string& name) {
  const Motion m = motion::motion_from_bvh(bvh);
  BvhFile layout;
  layout.frame_time = bvh.frame_time;
  BvhJoint root;
  root.name = name;
  root.parent = -1;
  layout.joints.push_back(root);
  for (BvhJoint joint : bvh.joints) {
    joint.parent += 1;
    if (joint.end_site) joint.end_site = Eigen::Vector3d::Zero();
    layout.joints.push_back(joint);
  }
  // The old root's OFFSET is not where it is: its position channels say.
  layout.joints[1].offset = m.root_positions[0] + Eigen::Vector3d(3, -1, 2);
  for (BvhJoint& joint : layout.joints) {
    std::vector<ChannelType> channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    for (const ChannelType c : joint.channels)
      if (motion::is_rotation(c)) channels.push_back(c);
    if (channels.size() == 3) channels.insert(channels.end(), {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation});
    joint.channels = channels;
  }
  Motion out;
  out.skeleton = motion::skeleton_from_bvh(layout);
  out.fps = m.fps;
  out.frames = m.frames;
  const int n = out.joint_count();
  out.rotations.resize(static_cast<std::size_t>(m.frames) * n);
  out.translations.resize(out.rotations.size());
  out.root_positions.assign(static_cast<std::size_t>(m.frames), Eigen::Vector3d::Zero());
  for (int t = 0; t < m.frames; ++t) {
    out.rotation(t, 0) = Eigen::Quaterniond::Identity();
    out.translations[out.index(t, 0)].setZero();
    for (int j = 1; j < n; ++j) {
      out.rotation(t, j) = m.rotation(t, j - 1);
      out.translations[out.index(t, j)] = j == 1 ? m.root_positions[t] : m.skeleton.offsets[j - 1];
    }
  }
  return motion::bvh_from_motion(out, layout);
}

BvhFile with_extra_joints(const BvhFile& bvh, const std::string& parent, const std::vector<std::string>& names) {
  const auto it = std::find_if(bvh.joints.begin(), bvh.joints.end(), [&](const BvhJoint& j) { return j.name == parent; });
  const int p = static_cast<int>(it - bvh.joints.begin());
  // Insert after the parent's subtree so that subtrees stay contiguous.
  int end = p + 1;
  while (end < bvh.joint_count()) {
    int up = bvh.joints[end].parent;
    while (up >= 0 && up != p) up = bvh.joints[up].parent;
    if (up != p) break;
    ++end;
  }
  BvhFile layout = bvh;
  std::vector<BvhJoint> added;
  for (std::size_t k = 0; k < names.size(); ++k) {
    BvhJoint joint;
    joint.name = names[k];
    joint.parent = p;
    joint.offset = Eigen::Vector3d(0.3 * (static_cast<double>(k) + 1), 0.1, 0.2);
    joint.channels = {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    joint.end_site = Eigen::Vector3d(0.4, 0, 0);
    added.push_back(joint);
  }
  for (BvhJoint& joint : layout.joints)
    if (joint.parent >= end) joint.parent += static_cast<int>(names.size());
  layout.joints.insert(layout.joints.begin() + end, added.begin(), added.end());
  const Motion m = motion::motion_from_bvh(bvh);
  Motion out;
  out.skeleton = motion::skeleton_from_bvh(layout);
  out.fps = m.fps;
  out.frames = m.frames;
  out.root_positions = m.root_positions;
  out.rotations.resize(static_cast<std::size_t>(m.frames) * layout.joints.size());
  for (int t = 0; t < m.frames; ++t) {
    for (int j = 0, from = 0; j < static_cast<int>(layout.joints.size()); ++j) {
      if (j >= end && j < end + static_cast<int>(names.size())) {
        const double angle = 0.4 * std::sin(0.05 * t + (j - end));
        out.rotation(t, j) = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
      } else {
        out.rotation(t, j) = m.rotation(t, from++);
      }
    }
  }
  return motion::bvh_from_motion(out, layout);
}

BvhFile collar19(const BvhFile& aistpp) {
  const BvhFile kept = keep_joints(aistpp, {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg",
                                            "RightFoot", "Spine", "Spine1", "Neck1", "Head", "LeftShoulder", "LeftArm",
                                            "LeftForeArm", "LeftHand", "RightShoulder", "RightArm", "RightForeArm",
                                            "RightHand"});
  return with_rotation_order(
      renamed(kept, {{"LeftUpLeg", "LeftHip"}, {"LeftLeg", "LeftKnee"}, {"LeftFoot", "LeftAnkle"},
                     {"RightUpLeg", "RightHip"}, {"RightLeg", "RightKnee"}, {"RightFoot", "RightAnkle"},
                     {"Spine", "Chest"}, {"Spine1", "Chest2"}, {"Neck1", "Neck"}, {"LeftShoulder", "LeftCollar"},
                     {"LeftArm", "LeftShoulder"}, {"LeftForeArm", "LeftElbow"}, {"LeftHand", "LeftWrist"},
                     {"RightShoulder", "RightCollar"}, {"RightArm", "RightShoulder"}, {"RightForeArm", "RightElbow"},
                     {"RightHand", "RightWrist"}}),
      "ZXY");
}

BvhFile h36m17(const BvhFile& aistpp) {
  const BvhFile kept = keep_joints(aistpp, {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg",
                                            "RightFoot", "Spine", "Spine1", "Neck1", "Head", "LeftArm", "LeftForeArm",
                                            "LeftHand", "RightArm", "RightForeArm", "RightHand"},
                                   /*end_sites=*/false);
  return renamed(kept, {{"Hips", "Hip"}, {"LeftUpLeg", "LHip"}, {"LeftLeg", "LKnee"}, {"LeftFoot", "LFoot"},
                        {"RightUpLeg", "RHip"}, {"RightLeg", "RKnee"}, {"RightFoot", "RFoot"}, {"Spine1", "Thorax"},
                        {"Neck1", "Neck"}, {"LeftArm", "LShoulder"}, {"LeftForeArm", "LElbow"}, {"LeftHand", "LWrist"},
                        {"RightArm", "RShoulder"}, {"RightForeArm", "RElbow"}, {"RightHand", "RWrist"}});
}

BvhFile smpl_named(const BvhFile& aistpp) {
  return renamed(aistpp, {{"Hips", "Pelvis"},         {"LHipJoint", "L_HipBase"},     {"LeftUpLeg", "L_Hip"},
                          {"LeftLeg", "L_Knee"},       {"LeftFoot", "L_Ankle"},        {"LeftToeBase", "L_Foot"},
                          {"RHipJoint", "R_HipBase"},  {"RightUpLeg", "R_Hip"},        {"RightLeg", "R_Knee"},
                          {"RightFoot", "R_Ankle"},    {"RightToeBase", "R_Foot"},     {"LowerBack", "Spine0"},
                          {"Spine", "Spine1"},         {"Spine1", "Spine3"},           {"Neck", "Neck0"},
                          {"Neck1", "Neck"},           {"LeftShoulder", "L_Collar"},   {"LeftArm", "L_Shoulder"},
                          {"LeftForeArm", "L_Elbow"},  {"LeftHand", "L_Wrist"},        {"LeftHandIndex1", "L_Hand"},
                          {"RightShoulder", "R_Collar"}, {"RightArm", "R_Shoulder"},   {"RightForeArm", "R_Elbow"},
                          {"RightHand", "R_Wrist"},    {"RightHandIndex1", "R_Hand"}});
}

BvhFile mixamo_named(const BvhFile& aistpp) {
  BvhFile out = renamed(aistpp, {{"Spine1", "Spine2"}, {"Neck1", "Neck0"}});
  out = renamed(out, {{"Neck", "NeckBase"}});
  out = renamed(out, {{"Neck0", "Neck"}});
  for (BvhJoint& joint : out.joints) joint.name = "mixamorig:" + joint.name;
  return out;
}

BvhFile one_spine(const BvhFile& aistpp) {
  std::vector<std::string> keep;
  for (const BvhJoint& joint : aistpp.joints)
    if (joint.name != "Spine1") keep.push_back(joint.name);
  return keep_joints(aistpp, keep);
}

BvhFile humanoid_suffixed(const BvhFile& aistpp) {
  const BvhFile kept = keep_joints(aistpp, {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg",
                                            "RightLeg", "RightFoot", "RightToeBase", "Spine", "Spine1", "Neck1", "Head",
                                            "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "RightShoulder",
                                            "RightArm", "RightForeArm", "RightHand"});
  const BvhFile named = renamed(
      kept, {{"LeftUpLeg", "UpperLeg_L"}, {"LeftLeg", "LowerLeg_L"}, {"LeftFoot", "Foot_L"}, {"LeftToeBase", "Toes_L"},
             {"RightUpLeg", "UpperLeg_R"}, {"RightLeg", "LowerLeg_R"}, {"RightFoot", "Foot_R"}, {"RightToeBase", "Toes_R"},
             {"Spine1", "Chest"}, {"Neck1", "Neck"}, {"LeftShoulder", "Shoulder_L"}, {"LeftArm", "UpperArm_L"},
             {"LeftForeArm", "LowerArm_L"}, {"LeftHand", "Hand_L"}, {"RightShoulder", "Shoulder_R"},
             {"RightArm", "UpperArm_R"}, {"RightForeArm", "LowerArm_R"}, {"RightHand", "Hand_R"}});
  return with_reference_root(with_rotation_order(rest_along_x(named), "ZXY"), "joint_Root");
}

}  // namespace dancepro::test
