// Canonical tracks: FK of the canonical joints, rates and fractional frames.
#include "dancepro/pipeline/canonical_track.hpp"

#include <gtest/gtest.h>

#include "dancepro/eval/beat_align.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "feedback_dances.hpp"
#include "pipeline_fixtures.hpp"
#include "support/dancer_files.hpp"

namespace dancepro::pipeline {
namespace {

TEST(CanonicalTrack, HoldsTheFkPositionsOfTheCanonicalJoints) {
  const motion::Motion m = motion::motion_from_bvh(testing::val_inputs(0).bvh);
  const CanonicalTrack track = canonical_track(m, motion::kAistppCanonicalJoints);
  const std::vector<Eigen::Vector3d> all = motion::global_positions(m);
  ASSERT_EQ(track.frames, m.frames);
  EXPECT_EQ(track.fps, m.fps);
  for (int t : {0, 100, m.frames - 1})
    for (int c = 0; c < motion::kCanonicalJointCount; ++c)
      EXPECT_EQ(track.at(t, c), all[m.index(t, motion::kAistppCanonicalJoints[c])]);
}

TEST(CanonicalTrack, From120To60FpsKeepsEverySecondFrame) {
  const motion::BvhFile at_120 = test::at_rate(testing::val_inputs(0).bvh, 120);
  const CanonicalTrack track = testing::aistpp_track(at_120);
  const CanonicalTrack halved = track_at_rate(track, 60);
  EXPECT_EQ(halved.fps, 60);
  ASSERT_EQ(halved.frames, (track.frames - 1) / 2 + 1);
  for (int t = 0; t < halved.frames; ++t)
    for (int c = 0; c < motion::kCanonicalJointCount; ++c) ASSERT_EQ(halved.at(t, c), track.at(2 * t, c));
}

TEST(CanonicalTrack, FractionalFramesBlendTheirNeighboursAndClampAtTheEnds) {
  const CanonicalTrack track = testing::aistpp_track(testing::val_inputs(0).bvh);
  const std::vector<double> frames = {2.25, -3, 1e9, 7};
  const CanonicalTrack at = track_at_frames(track, frames);
  ASSERT_EQ(at.frames, 4);
  for (int c = 0; c < motion::kCanonicalJointCount; ++c) {
    EXPECT_TRUE(at.at(0, c).isApprox(0.75 * track.at(2, c) + 0.25 * track.at(3, c), 1e-15));
    EXPECT_EQ(at.at(1, c), track.at(0, c));
    EXPECT_EQ(at.at(2, c), track.at(track.frames - 1, c));
    EXPECT_EQ(at.at(3, c), track.at(7, c));
  }
  EXPECT_THROW(track_at_frames(track, std::vector<double>{std::nan("")}), Error);
  EXPECT_THROW(track_at_frames(CanonicalTrack{}, frames), Error);
}

TEST(CanonicalTrack, KinematicBeatsAreThoseEnhanceFindsOnTheRig) {
  // enhance takes eval::motion_beats on every rig joint's FK, restricted to the canonical joints.
  const motion::Motion m = motion::motion_from_bvh(testing::val_inputs(0).bvh);
  const std::vector<int> joints(motion::kAistppCanonicalJoints.begin(), motion::kAistppCanonicalJoints.end());
  EXPECT_EQ(kinematic_beats(canonical_track(m, motion::kAistppCanonicalJoints)),
            eval::motion_beats(motion::global_positions(m), m.joint_count(), joints));
}

}  // namespace
}  // namespace dancepro::pipeline
