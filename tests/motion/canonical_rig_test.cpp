// The canonical rig on dancers' files as they come (tests/support/dancer_files.hpp): roles found,
// End Site tips, synthesised tips and spines, up axes, units, and the way back to the file.
#include "dancepro/motion/canonical_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/rotations_from_directions.hpp"
#include "support/dancer_files.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

BvhFile aistpp() {
  static const BvhFile file = read_bvh(test::val_dance(0).bvh);
  return file;
}

CanonicalRig rig_of(const BvhFile& bvh, const RigOptions& options = {}) {
  CanonicalRig rig = make_rig(skeleton_from_bvh(bvh), options, "dance.bvh");
  frame_rig(rig, motion_from_bvh(bvh), options, "dance.bvh");
  return rig;
}

RoleSource source_of(const CanonicalRig& rig, std::string_view role) {
  return rig.sources[static_cast<std::size_t>(canonical_role_index(role))];
}

// Largest distance between two position arrays of the same shape.
double largest_difference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

// Positions of the file joints of a rig motion (the added joints dropped).
std::vector<Eigen::Vector3d> file_positions(const CanonicalRig& rig, const Motion& rig_motion) {
  return global_positions(from_rig_motion(rig, rig_motion));
}

TEST(CanonicalRig, AnAistppFileNeedsNothingAdded) {
  const CanonicalRig rig = rig_of(aistpp());
  EXPECT_EQ(rig.map_name, "aistpp");
  EXPECT_EQ(rig.skeleton.joint_count(), 27);
  EXPECT_EQ(rig.canonical, kAistppCanonicalJoints);
  for (const RoleSource s : rig.sources) EXPECT_EQ(s, RoleSource::Joint);
  EXPECT_TRUE(rig.pass_through.empty());
  EXPECT_EQ(rig.up_axis, "y");
  EXPECT_TRUE(rig.up_detected);
  EXPECT_NEAR(rig.scale, 1, 1e-3);  // its leg is the AIST++ leg the scale is measured against
}

TEST(CanonicalRig, TipsThatAreEndSitesBecomeJointsThere) {
  const BvhFile file = test::collar19(aistpp());
  ASSERT_EQ(file.joint_count(), 19);
  const CanonicalRig rig = rig_of(file);
  EXPECT_EQ(rig.map_name, "collar19");
  for (const char* tip : {"left_toe", "right_toe", "left_hand_index", "right_hand_index"})
    EXPECT_EQ(source_of(rig, tip), RoleSource::EndSite) << tip;
  EXPECT_EQ(source_of(rig, "head"), RoleSource::Joint);
  // The End Site joint sits at the End Site: the AIST++ toe is 2.023 from the ankle.
  const BoneLengths lengths = canonical_bone_lengths(rig.skeleton, rig.canonical);
  EXPECT_NEAR(lengths[4], 2.0230, 1e-4);
  EXPECT_NEAR(lengths[16], 0.75, 1e-9);
  EXPECT_EQ(rig.skeleton.joint_count(), 23);
  const auto notes = rig.assumptions();
  EXPECT_NE(std::find(notes.begin(), notes.end(), "left_toe: the End Site of LeftAnkle"), notes.end());
}

TEST(CanonicalRig, MissingTipsAreSynthesisedInProportionToTheSkeleton) {
  const CanonicalRig rig = rig_of(test::h36m17(aistpp()));
  EXPECT_EQ(rig.map_name, "h36m");
  for (const char* tip : {"left_toe", "right_toe", "left_hand_index", "right_hand_index"})
    EXPECT_EQ(source_of(rig, tip), RoleSource::Synthesised) << tip;
  // The skeleton is AIST++'s, so the ratio is 1 and the lengths are AIST++'s, to the rounding of
  // the kept bones' lengths in the DESIGN table (4 decimals).
  const BoneLengths lengths = canonical_bone_lengths(rig.skeleton, rig.canonical);
  EXPECT_NEAR(lengths[4], 2.0230, 2e-3);
  EXPECT_NEAR(lengths[20], 0.75, 1e-3);
  // The hand tip continues the forearm; the toe points forward (+z here) and down.
  const std::vector<Eigen::Vector3d> rest = rest_positions(rig.skeleton);
  const Eigen::Vector3d forearm = (rest[rig.canonical[15]] - rest[rig.canonical[14]]).normalized();
  EXPECT_NEAR((rest[rig.canonical[16]] - rest[rig.canonical[15]]).normalized().dot(forearm), 1, 1e-12);
  const Eigen::Vector3d toe = rest[rig.canonical[4]] - rest[rig.canonical[3]];
  EXPECT_GT(toe.z(), 0.9 * toe.norm());
  EXPECT_LT(toe.y(), 0);
}

TEST(CanonicalRig, OneSpineJointPlaysSpine1AndTheLowerSpineIsSynthesised) {
  const CanonicalRig rig = rig_of(test::one_spine(aistpp()));
  EXPECT_EQ(source_of(rig, "spine"), RoleSource::Synthesised);
  EXPECT_EQ(rig.skeleton.names[rig.canonical[10]], "Spine");
  ASSERT_EQ(rig.pass_through.size(), 1u);
  EXPECT_EQ(rig.pass_through[0], rig.canonical[9]);
  // FK of the file's joints is unchanged by the inserted joint.
  const Motion file_motion = motion_from_bvh(test::one_spine(aistpp()));
  EXPECT_LT(largest_difference(file_positions(rig, to_rig_motion(rig, file_motion)), global_positions(file_motion)), 1e-9);
}

TEST(CanonicalRig, DirectionsOfTheFileItselfGiveItsMotionBackThroughASynthesisedMiddle) {
  const BvhFile file = test::one_spine(aistpp());
  const CanonicalRig rig = rig_of(file);
  const Motion rig_motion = to_rig_motion(rig, motion_from_bvh(file));
  const Motion solved = rotations_from_directions(rig_motion, rig.canonical, bone_directions(rig_motion, rig.canonical),
                                                  rig.pass_through);
  // A rigid motion's own directions are consistent: every joint lands where it was (float64
  // round-off over a chain of a dozen rotations, × positions of ~20 units).
  EXPECT_LT(largest_difference(file_positions(rig, solved), file_positions(rig, rig_motion)), 1e-9);
}

TEST(CanonicalRig, AZUpFileIsTurnedYUpAndBack) {
  const BvhFile file = test::z_up(aistpp());
  const CanonicalRig rig = rig_of(file);
  EXPECT_EQ(rig.up_axis, "z");
  // The rig motion of the Z-up file is the y-up original (the same figure turned back).
  const Motion original = motion_from_bvh(aistpp());
  const Motion turned = to_rig_motion(rig, motion_from_bvh(file));
  EXPECT_LT(largest_difference(global_positions(turned), global_positions(original)), 1e-9);
  const Motion back = from_rig_motion(rig, turned);
  EXPECT_LT(largest_difference(global_positions(back), global_positions(motion_from_bvh(file))), 1e-9);
}

TEST(CanonicalRig, ADancerFacingAnotherWayIsTurnedToFacePlusZAndBack) {
  const CanonicalRig plain = rig_of(aistpp());
  EXPECT_EQ(plain.facing_axis, "z");
  EXPECT_TRUE(plain.facing_detected);
  EXPECT_EQ(plain.facing_turn.coeffs(), Eigen::Quaterniond::Identity().coeffs());  // AIST++ is not turned
  const Motion original = to_rig_motion(plain, motion_from_bvh(aistpp()));
  for (const auto& [degrees, axis] : std::vector<std::pair<double, std::string>>{{90, "x"}, {180, "-z"}, {-90, "-x"}}) {
    const BvhFile file = test::turned(aistpp(), degrees);
    const CanonicalRig rig = rig_of(file);
    EXPECT_EQ(rig.facing_axis, axis) << degrees;
    // The networks see the dance as the unturned file gives it (float64 round-off of an Euler
    // round trip and two turns, × positions of ~20 units), and the output is turned back.
    const Motion rig_motion = to_rig_motion(rig, motion_from_bvh(file));
    EXPECT_LT(largest_difference(global_positions(rig_motion), global_positions(original)), 1e-9) << degrees;
    EXPECT_LT(largest_difference(file_positions(rig, rig_motion), global_positions(motion_from_bvh(file))), 1e-9);
  }
  // A Z-up file faces -y in its own axes, which turn y-up to +z: no turn.
  const CanonicalRig z_up = rig_of(test::z_up(aistpp()));
  EXPECT_EQ(z_up.facing_axis, "-y");
  EXPECT_LT((z_up.facing_turn.coeffs() - Eigen::Quaterniond::Identity().coeffs()).norm(), 1e-12);
}

TEST(CanonicalRig, TheFacingCanBeGivenButNotAlongTheUpAxis) {
  RigOptions options;
  options.facing = "-z";
  const CanonicalRig rig = rig_of(aistpp(), options);
  EXPECT_EQ(rig.facing_axis, "-z");
  EXPECT_FALSE(rig.facing_detected);
  EXPECT_LT((rig.facing_turn * Eigen::Vector3d(0, 0, -1) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  options.facing = "-y";
  try {
    rig_of(aistpp(), options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "dance.bvh");
    EXPECT_NE(e.message().find("--facing -y is the up axis (y)"), std::string::npos) << e.message();
  }
  options.facing = "north";
  EXPECT_THROW(rig_of(aistpp(), options), Error);
}

TEST(CanonicalRig, TheUpAxisCanBeGiven) {
  RigOptions options;
  options.up = "z";
  const CanonicalRig rig = rig_of(test::z_up(aistpp()), options);
  EXPECT_EQ(rig.up_axis, "z");
  EXPECT_FALSE(rig.up_detected);
  options.up = "w";
  EXPECT_THROW(rig_of(aistpp(), options), Error);
}

TEST(CanonicalRig, UnitsAreDetectedFromTheLegLength) {
  // AIST++'s leg (13.73 units) is 0.82 m: a file in metres, centimetres and inches.
  const double metres = 0.82 / kAistppLegLength;
  EXPECT_EQ(rig_of(test::scaled(aistpp(), metres)).units, "m");
  EXPECT_EQ(rig_of(test::scaled(aistpp(), 100 * metres)).units, "cm");
  EXPECT_EQ(rig_of(test::scaled(aistpp(), metres / 0.0254)).units, "in");
  const CanonicalRig aist = rig_of(aistpp());
  EXPECT_EQ(aist.units, "");  // about 6 cm per unit: no unit is near
  EXPECT_NEAR(aist.metres_per_unit, 0.0597, 1e-3);
  // The scale follows the skeleton, whatever its units.
  EXPECT_NEAR(rig_of(test::scaled(aistpp(), 100 * metres)).scale, 100 * metres, 1e-3);
  RigOptions given;
  given.units = "mm";
  EXPECT_EQ(rig_of(aistpp(), given).metres_per_unit, 0.001);
}

TEST(CanonicalRig, NamesAndNamespacesOfOtherPresetsAreFound) {
  EXPECT_EQ(rig_of(test::smpl_named(aistpp())).map_name, "smpl24");
  EXPECT_EQ(rig_of(test::mixamo_named(aistpp())).map_name, "mixamo");
}

TEST(CanonicalRig, ASkeletonWithoutHandsNamesTheMissingRolesAndTheWayToAMap) {
  const BvhFile handless = test::keep_joints(aistpp(), {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg",
                                                         "RightLeg", "RightFoot", "Spine", "Spine1", "Neck1", "Head",
                                                         "LeftArm", "RightArm"});
  RigOptions options;
  options.skeleton = "aistpp";
  try {
    make_rig(skeleton_from_bvh(handless), options, "handless.bvh");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "handless.bvh");
    EXPECT_NE(e.message().find("left_fore_arm"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("docs/skeletons.md"), std::string::npos) << e.message();
  }
}

TEST(CanonicalRig, AReferenceRootAboveTheHipsAndKeyedPositionsMoveTheDancerAsTheOriginal) {
  const BvhFile file = test::with_reference_root(test::rest_along_x(aistpp()), "Reference");
  const CanonicalRig rig = rig_of(file);
  EXPECT_EQ(rig.map_name, "aistpp");
  EXPECT_EQ(rig.skeleton.names[rig.canonical[0]], "Hips");
  // Every role is where the original's is in every frame: the track is the hips' position
  // channels, not their OFFSET, and the rest pose with bones along x changes no position (float64
  // round-off of two Euler round trips over a chain of a dozen rotations, × ~20 units).
  const Motion file_motion = motion_from_bvh(file), original = motion_from_bvh(aistpp());
  const std::vector<Eigen::Vector3d> here = select_canonical(
      global_positions(to_rig_motion(rig, file_motion)), rig.skeleton.joint_count(), rig.canonical);
  EXPECT_LT(largest_difference(here, select_canonical(global_positions(original), original.joint_count(),
                                                      kAistppCanonicalJoints)),
            1e-9);
  // Back to the file: the same translations.
  const Motion back = from_rig_motion(rig, to_rig_motion(rig, file_motion));
  ASSERT_EQ(back.translations.size(), file_motion.translations.size());
  for (std::size_t i = 0; i < back.translations.size(); ++i)
    ASSERT_LT((back.translations[i] - file_motion.translations[i]).norm(), 1e-12) << i;
}

TEST(CanonicalRig, ZeroLengthEndSitesPointNowhereSoTheHandTipsAreSynthesised) {
  const CanonicalRig rig = rig_of(test::humanoid_suffixed(aistpp()));
  EXPECT_EQ(rig.map_name, "humanoid");
  EXPECT_EQ(rig.skeleton.names[rig.canonical[0]], "Hips");
  EXPECT_EQ(rig.skeleton.names[rig.canonical[canonical_role_index("spine1")]], "Chest");
  EXPECT_EQ(source_of(rig, "left_hand_index"), RoleSource::Synthesised);
  EXPECT_EQ(source_of(rig, "right_hand_index"), RoleSource::Synthesised);
  EXPECT_EQ(source_of(rig, "head"), RoleSource::Joint);
}

TEST(CanonicalRig, ASynthesisedMiddleCarriesItsShareOfAKeyedBone) {
  const BvhFile file = test::with_reference_root(test::one_spine(aistpp()), "Reference");
  const CanonicalRig rig = rig_of(file);
  ASSERT_EQ(rig.pass_through.size(), 1u);
  Motion file_motion = motion_from_bvh(file);
  // Spine's keyed bone stretches over the dance: the inserted joint and Spine share it.
  const int spine = file_motion.skeleton.find("Spine");
  for (int t = 0; t < file_motion.frames; ++t)
    file_motion.translations[file_motion.index(t, spine)] *= 1 + 0.1 * std::sin(0.1 * t);
  const Motion rig_motion = to_rig_motion(rig, file_motion);
  EXPECT_LT(largest_difference(file_positions(rig, rig_motion), global_positions(file_motion)), 1e-9);
  const Motion back = from_rig_motion(rig, rig_motion);
  for (std::size_t i = 0; i < back.translations.size(); ++i)
    ASSERT_LT((back.translations[i] - file_motion.translations[i]).norm(), 1e-12) << i;
}

TEST(CanonicalRig, ACanonicalBoneWithoutLengthNamesItsJoints) {
  // AIST++'s LHipJoint sits on the hips (zero length): a map that makes it the hip joint.
  const std::filesystem::path map = test::output_dir("zero_bone_map") / "map.yaml";
  std::string text = "joints:\n";
  for (const auto& [role, joint] : std::vector<std::pair<std::string, std::string>>{
           {"hips", "Hips"}, {"left_up_leg", "LHipJoint"}, {"left_leg", "LeftLeg"}, {"left_foot", "LeftFoot"},
           {"left_toe", "LeftToeBase"}, {"right_up_leg", "RightUpLeg"}, {"right_leg", "RightLeg"},
           {"right_foot", "RightFoot"}, {"right_toe", "RightToeBase"}, {"spine", "Spine"}, {"spine1", "Spine1"},
           {"neck", "Neck1"}, {"head", "Head"}, {"left_arm", "LeftArm"}, {"left_fore_arm", "LeftForeArm"},
           {"left_hand", "LeftHand"}, {"left_hand_index", "LeftHandIndex1"}, {"right_arm", "RightArm"},
           {"right_fore_arm", "RightForeArm"}, {"right_hand", "RightHand"}, {"right_hand_index", "RightHandIndex1"}})
    text += "  " + role + ": " + joint + "\n";
  std::ofstream(map) << text;
  RigOptions options;
  options.skeleton = map.string();
  try {
    make_rig(skeleton_from_bvh(aistpp()), options, "dance.bvh");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "dance.bvh");
    EXPECT_NE(e.message().find("hips → left_up_leg (Hips → LHipJoint) has no length"), std::string::npos) << e.message();
  }
}

TEST(CanonicalRig, ASkeletonNoPresetFitsNamesTheClosestAndWhatItLacks) {
  std::map<std::string, std::string> names;
  for (const auto& joint : aistpp().joints)
    if (joint.name != "Hips" && joint.name != "Spine" && joint.name != "Head") names[joint.name] = "bone_" + joint.name;
  try {
    make_rig(skeleton_from_bvh(test::renamed(aistpp(), names)), {}, "rig.bvh");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "rig.bvh");
    // Several presets find the three; the first in order is named.
    EXPECT_NE(e.message().find("the closest, aistpp, finds 3 of the 21 roles (none for left_up_leg, left_leg"),
              std::string::npos)
        << e.message();
    EXPECT_NE(e.message().find("right_hand_index); write a joint map for it (docs/skeletons.md)"), std::string::npos)
        << e.message();
  }
}

TEST(CanonicalRig, AMapMayNameAnEndSiteForATipOnly) {
  EXPECT_NO_THROW(parse_joint_map("joints:\n  hips: H\n  left_toe: [{end_site: A}]\n"
                                  "  left_up_leg: a\n  left_leg: b\n  left_foot: A\n  right_up_leg: c\n  right_leg: d\n"
                                  "  right_foot: e\n  right_toe: f\n  spine: g\n  spine1: h\n  neck: i\n  head: j\n"
                                  "  left_arm: k\n  left_fore_arm: l\n  left_hand: m\n  left_hand_index: n\n  right_arm: o\n"
                                  "  right_fore_arm: p\n  right_hand: q\n  right_hand_index: r\n"));
  try {
    parse_joint_map("joints:\n  hips: {end_site: H}\n", "bad.yaml");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.message().find("not a tip"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace dancepro::motion
