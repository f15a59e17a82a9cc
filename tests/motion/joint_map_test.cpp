#include "dancepro/motion/joint_map.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/skeleton.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

// A skeleton from "Name<Parent" entries (the root without '<'), unit offsets.
Skeleton tree(const std::vector<std::string>& joints) {
  Skeleton skeleton;
  for (const std::string& entry : joints) {
    const auto bar = entry.find('<');
    skeleton.names.push_back(entry.substr(0, bar));
    skeleton.parents.push_back(bar == std::string::npos ? -1
                                                        : skeleton.find(entry.substr(bar + 1)));
    skeleton.offsets.emplace_back(0, 1, 0);
  }
  return skeleton;
}

// The 31-joint CMU mocap BVH hierarchy (cgspeed conversions).
Skeleton cmu_skeleton() {
  return tree({"Hips",
               "LHipJoint<Hips",
               "LeftUpLeg<LHipJoint",
               "LeftLeg<LeftUpLeg",
               "LeftFoot<LeftLeg",
               "LeftToeBase<LeftFoot",
               "RHipJoint<Hips",
               "RightUpLeg<RHipJoint",
               "RightLeg<RightUpLeg",
               "RightFoot<RightLeg",
               "RightToeBase<RightFoot",
               "LowerBack<Hips",
               "Spine<LowerBack",
               "Spine1<Spine",
               "Neck<Spine1",
               "Neck1<Neck",
               "Head<Neck1",
               "LeftShoulder<Spine1",
               "LeftArm<LeftShoulder",
               "LeftForeArm<LeftArm",
               "LeftHand<LeftForeArm",
               "LeftFingerBase<LeftHand",
               "LeftHandIndex1<LeftFingerBase",
               "LThumb<LeftHand",
               "RightShoulder<Spine1",
               "RightArm<RightShoulder",
               "RightForeArm<RightArm",
               "RightHand<RightForeArm",
               "RightFingerBase<RightHand",
               "RightHandIndex1<RightFingerBase",
               "RThumb<RightHand"});
}

// Mixamo's rig under the namespace `ns`, fingers trimmed to the index.
Skeleton mixamo_skeleton(const std::string& ns) {
  std::vector<std::string> joints = {
      "Hips",        "Spine<Hips", "Spine1<Spine",    "Spine2<Spine1",
      "Neck<Spine2", "Head<Neck",  "HeadTop_End<Head"};
  for (const std::string side : {"Left", "Right"}) {
    for (const std::string entry :
         {"Shoulder<Spine2", "Arm<@Shoulder", "ForeArm<@Arm", "Hand<@ForeArm", "HandIndex1<@Hand",
          "HandIndex2<@HandIndex1", "UpLeg<Hips", "Leg<@UpLeg", "Foot<@Leg", "ToeBase<@Foot",
          "Toe_End<@ToeBase"}) {
      std::string named = side + entry;
      if (const auto at = named.find('@'); at != std::string::npos) named.replace(at, 1, side);
      joints.push_back(named);
    }
  }
  for (std::string& entry : joints) {
    entry.insert(0, ns);
    if (const auto bar = entry.find('<'); bar != std::string::npos) entry.insert(bar + 1, ns);
  }
  return tree(joints);
}

// SMPL's 24 joints in its own order, under the smplx package's names.
Skeleton smpl_skeleton() {
  const std::vector<std::string> names = {
      "pelvis",     "left_hip",    "right_hip",    "spine1",      "left_knee",     "right_knee",
      "spine2",     "left_ankle",  "right_ankle",  "spine3",      "left_foot",     "right_foot",
      "neck",       "left_collar", "right_collar", "head",        "left_shoulder", "right_shoulder",
      "left_elbow", "right_elbow", "left_wrist",   "right_wrist", "left_hand",     "right_hand"};
  const std::vector<int> parents = {-1, 0, 0, 0,  1,  2,  3,  4,  5,  6,  7,  8,
                                    9,  9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
  std::vector<Eigen::Vector3d> offsets(24, Eigen::Vector3d(0, 1, 0));
  return test::make_skeleton(names, parents, offsets);
}

std::vector<std::string> found_names(const JointMapMatch& match, const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const int j : match.joints) names.push_back(j < 0 ? "-" : skeleton.names[j]);
  return names;
}

TEST(JointMap, ThePresetsAreShipped) {
  EXPECT_EQ(joint_map_presets(), (std::vector<std::string>{"aistpp", "cmu", "collar19", "h36m", "humanoid", "mixamo", "smpl24"}));
  for (const auto& name : joint_map_presets()) EXPECT_EQ(load_joint_map(name).name, name);
}

TEST(JointMap, AistppPresetGivesTheAuthorsChosenJoints) {
  const Skeleton skeleton = skeleton_from_bvh(read_bvh(test::first_shared_dance()));
  EXPECT_EQ(resolve_canonical_joints(load_joint_map("aistpp"), skeleton), kAistppCanonicalJoints);
}

TEST(JointMap, CmuPresetSkipsFingerBaseAndThumbs) {
  const Skeleton skeleton = cmu_skeleton();
  const CanonicalJoints joints = resolve_canonical_joints(load_joint_map("cmu"), skeleton);
  EXPECT_EQ(skeleton.names[joints[16]], "LeftHandIndex1");
  EXPECT_EQ(skeleton.names[joints[11]], "Neck1");
  EXPECT_EQ(skeleton.names[joints[20]], "RightHandIndex1");
}

TEST(JointMap, MixamoPresetIgnoresTheNamespace) {
  for (const std::string ns : {"mixamorig:", "mixamorig1:", ""}) {
    const Skeleton skeleton = mixamo_skeleton(ns);
    const JointMapMatch match = match_joint_map(load_joint_map("mixamo"), skeleton);
    EXPECT_TRUE(match.complete()) << ns;
    EXPECT_EQ(skeleton.names[match.joints[10]], ns + "Spine2");  // spine1: where the arms hang
    EXPECT_EQ(skeleton.names[match.joints[4]], ns + "LeftToeBase");
  }
}

TEST(JointMap, Smpl24PresetAcceptsTheSmplxSpelling) {
  const Skeleton skeleton = smpl_skeleton();
  const CanonicalJoints joints = resolve_canonical_joints(load_joint_map("smpl24"), skeleton);
  const std::vector<std::string> expected = {
      "pelvis",      "left_hip",      "left_knee",  "left_ankle", "left_foot", "right_hip",
      "right_knee",  "right_ankle",   "right_foot", "spine1",     "spine3",    "neck",
      "head",        "left_shoulder", "left_elbow", "left_wrist", "left_hand", "right_shoulder",
      "right_elbow", "right_wrist",   "right_hand"};
  for (int c = 0; c < kCanonicalJointCount; ++c) EXPECT_EQ(skeleton.names[joints[c]], expected[c]);
}

TEST(JointMap, MatchReportsMissingRoles) {
  Skeleton skeleton = cmu_skeleton();
  skeleton.names[skeleton.find("LeftToeBase")] = "LeftToe";
  const JointMapMatch match = match_joint_map(load_joint_map("cmu"), skeleton);
  EXPECT_EQ(match.missing(), std::vector<int>{4});
  EXPECT_FALSE(match.complete());
  EXPECT_EQ(found_names(match, skeleton)[4], "-");
}

TEST(JointMap, MissingJointIsAnErrorNamingTheRoleAndTheFiles) {
  Skeleton skeleton = cmu_skeleton();
  skeleton.names[skeleton.find("LeftToeBase")] = "LeftToe";
  const JointMap map = load_joint_map("cmu");
  try {
    resolve_canonical_joints(map, skeleton, "dance.bvh");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "dance.bvh");
    EXPECT_NE(e.message().find("'left_toe'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("LeftToeBase"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find(map.source), std::string::npos) << e.what();
  }
}

TEST(JointMap, AJointOutsideItsCanonicalParentIsMisplaced) {
  // A map that calls the neck "LeftShoulder" (below Spine1, as a neck must be): then the head
  // (Head) no longer hangs from the canonical neck, and the left arm hangs from it instead of
  // from spine1.
  std::string yaml = "joints:\n";
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    const std::string name = load_joint_map("cmu").candidates[c][0];
    yaml +=
        "  " + std::string(kCanonicalRoles[c]) + ": " + (c == 11 ? "LeftShoulder" : name) + "\n";
  }
  const JointMap map = parse_joint_map(yaml, "bent.yaml");
  const JointMapMatch match = match_joint_map(map, cmu_skeleton());
  EXPECT_EQ(match.misplaced, (std::vector<int>{12, 13}));
  EXPECT_THROW(resolve_canonical_joints(map, cmu_skeleton()), Error);
}

TEST(JointMap, DetectFindsThePresetOfEachFamily) {
  EXPECT_EQ(detect_joint_map(skeleton_from_bvh(read_bvh(test::first_shared_dance())))->name,
            "aistpp");
  EXPECT_EQ(detect_joint_map(mixamo_skeleton("mixamorig:"))->name, "mixamo");
  EXPECT_EQ(detect_joint_map(smpl_skeleton())->name, "smpl24");
  EXPECT_FALSE(detect_joint_map(tree({"Root", "Tail<Root"})).has_value());
}

TEST(JointMap, ParseAcceptsOneNameOrAList) {
  std::string yaml = "name: test\nignore_namespace: true\njoints:\n";
  for (int c = 0; c < kCanonicalJointCount; ++c) {
    yaml += "  " + std::string(kCanonicalRoles[c]) + (c == 0 ? ": [Pelvis, Hips]\n" : ": J\n");
  }
  const JointMap map = parse_joint_map(yaml);
  EXPECT_EQ(map.name, "test");
  EXPECT_TRUE(map.ignore_namespace);
  EXPECT_EQ(map.candidates[0], (std::vector<std::string>{"Pelvis", "Hips"}));
  EXPECT_EQ(map.candidates[20], std::vector<std::string>{"J"});
}

// The error of parsing `yaml`, with its line.
Error parse_error(const std::string& yaml) {
  try {
    parse_joint_map(yaml, "m.yaml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return Error("none");
}

TEST(JointMap, ParseRejectsUnknownRolesAndKeysWithTheirLine) {
  const Error role = parse_error("joints:\n  hips: Hips\n  tail: Tail\n");
  EXPECT_EQ(role.line(), 3);
  EXPECT_EQ(role.message(), "unknown canonical role 'tail'");
  const Error key = parse_error("name: x\nbones: {}\n");
  EXPECT_EQ(key.line(), 2);
  EXPECT_EQ(key.message(), "unknown key 'bones'");
}

TEST(JointMap, ParseRejectsMissingRepeatedAndEmptyRoles) {
  EXPECT_NE(
      parse_error("joints:\n  hips: Hips\n").message().find("lacks canonical role 'left_up_leg'"),
      std::string::npos);
  EXPECT_EQ(parse_error("joints:\n  hips: Hips\n  hips: Root\n").message(),
            "role 'hips' given twice");
  EXPECT_EQ(parse_error("joints:\n  hips: []\n").line(), 2);
  EXPECT_EQ(parse_error("joints: [a, b]\n").message(), "'joints' must be a map of roles");
  EXPECT_EQ(parse_error("joints:\n  hips: [Hips\n").file(), "m.yaml");  // YAML syntax
}

TEST(JointMap, LoadRejectsAnUnknownPreset) {
  try {
    load_joint_map("kinect");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("aistpp, cmu, collar19, h36m, humanoid, mixamo, smpl24"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dancepro::motion
