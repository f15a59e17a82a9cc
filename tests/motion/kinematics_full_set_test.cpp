// The long check of the kinematics (ctest label `long`, not in the default run): on every one of
// the 1,020 split dances of the full AIST++ set, bone directions → rotations reproduces the
// dance, and the MotionEnc features are well formed.
#include <gtest/gtest.h>

#include <cmath>

#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion_features.hpp"
#include "dancepro/motion/rotations_from_directions.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

TEST(KinematicsFullSet, DirectionsGiveBackEverySplitDance) {
  DANCEPRO_REQUIRE_FULL_DATA();
  const auto names = test::split_dance_names();
  ASSERT_EQ(names.size(), 1020u);
  double worst = 0;
  long frames = 0;
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    const Motion dance = test::load_motion(test::full_data_dir() / "bvh" / (name + ".bvh"));
    frames += dance.frames;
    // From an identity reference: nothing of the dance but its directions goes in.
    Motion reference = dance;
    std::fill(reference.rotations.begin(), reference.rotations.end(),
              Eigen::Quaterniond::Identity());
    const Motion rebuilt = rotations_from_directions(
        reference, kAistppCanonicalJoints, bone_directions(dance, kAistppCanonicalJoints));
    const double distance = test::max_distance(global_positions(rebuilt), global_positions(dance));
    // Tolerance: rebuilt_position_tolerance (kinematics_fixtures.hpp); the full set's dances
    // stay within the val/test set's reach (AIST++ capture volume).
    EXPECT_LT(distance, test::rebuilt_position_tolerance());
    worst = std::max(worst, distance);
  }
  EXPECT_EQ(frames, 860330);  // DESIGN §3.2
  RecordProperty("worst_distance", std::to_string(worst));
}

TEST(KinematicsFullSet, MotionFeaturesAreFiniteAndPeakAtOne) {
  DANCEPRO_REQUIRE_FULL_DATA();
  for (const auto& name : test::split_dance_names()) {
    SCOPED_TRACE(name);
    const Motion dance = test::load_motion(test::full_data_dir() / "bvh" / (name + ".bvh"));
    const auto features =
        motion_features(select_canonical(global_positions(dance), 27, kAistppCanonicalJoints));
    double max_v = 0, max_a = 0;
    for (std::size_t i = 0; i < features.size(); i += 2) {
      ASSERT_TRUE(std::isfinite(features[i]) && std::isfinite(features[i + 1]));
      max_v = std::max(max_v, features[i]);
      max_a = std::max(max_a, features[i + 1]);
    }
    EXPECT_EQ(max_v, 1.0);
    EXPECT_EQ(max_a, 1.0);
  }
}

}  // namespace
}  // namespace dancepro::motion
