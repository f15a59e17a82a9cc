#include "dancepro/augment/key_frames.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

TEST(KeyCount, IsOnePerSpacingAndAtLeastTheMinimum) {
  EXPECT_EQ(key_count(720), 4);
  EXPECT_EQ(key_count(900), 5);
  EXPECT_EQ(key_count(2878), 15);
  EXPECT_EQ(key_count(100, {.spacing = 180, .min_count = 2}), 2);
}

TEST(KeyFrames, SnapToTheBeatAtOrAfterTheRoundedPosition) {
  // T = 481: nominal 0, 160, 320, 480.
  const std::vector<int> beats = {0, 110, 165, 330, 480};
  const auto keys = key_frames(beats, 481);
  EXPECT_TRUE(keys.snapped);
  EXPECT_EQ(keys.frames, (std::vector<int>{0, 165, 330, 480}));
}

TEST(KeyFrames, APreviousBeatWinsWhenStrictlyCloser) {
  const std::vector<int> beats = {0, 150, 200, 315, 480};
  EXPECT_EQ(key_frames(beats, 481).frames, (std::vector<int>{0, 150, 315, 480}));
}

TEST(KeyFrames, BeatZeroIsNeverThePreviousCandidate) {
  // Nominal 160: the first beat >= 160 is 400 (index 1); beat 0 (index 0) may not be taken, so
  // both inner keys collapse onto 400 and the fallback runs.
  const std::vector<int> beats = {0, 400, 480};
  const auto keys = key_frames(beats, 481);
  EXPECT_FALSE(keys.snapped);
  EXPECT_EQ(keys.frames, (std::vector<int>{0, 160, 320, 480}));
}

TEST(KeyFrames, TiesGoToTheLaterBeat) {
  // T = 481, nominal 160: beats 150 and 170 are equally far; the later one is taken.
  const std::vector<int> beats = {0, 150, 170, 320, 480};
  EXPECT_EQ(key_frames(beats, 481).frames, (std::vector<int>{0, 170, 320, 480}));
}

TEST(KeyFrames, FallbackFloorsTheNominalPositions) {
  // T = 600: nominal 0, 199.67, 399.33, 599; with only the end beats every inner key snaps to 599.
  const auto keys = key_frames(std::vector<int>{0, 599}, 600);
  EXPECT_FALSE(keys.snapped);
  EXPECT_EQ(keys.frames, (std::vector<int>{0, 199, 399, 599}));
}

TEST(KeyFrames, HalfwayNominalPositionsRoundToEven) {
  // T = 903, K = 5: nominal 676.5 rounds to 676 (half to even; half up would give 677).
  const std::vector<int> beats = {0, 226, 451, 676, 677, 902};
  EXPECT_EQ(key_frames(beats, 903).frames, (std::vector<int>{0, 226, 451, 676, 902}));
}

TEST(KeyFrames, AreStrictlyIncreasingAndInsideTheClip) {
  for (int frames = 4; frames < 3000; frames += 37) {
    std::vector<int> beats;
    for (int t = 0; t < frames - 1; t += 61) beats.push_back(t);
    beats.push_back(frames - 1);
    const auto keys = key_frames(beats, frames);
    ASSERT_EQ(static_cast<int>(keys.frames.size()), key_count(frames)) << frames;
    ASSERT_EQ(keys.frames.front(), 0);
    ASSERT_EQ(keys.frames.back(), frames - 1);
    for (std::size_t n = 1; n < keys.frames.size(); ++n)
      ASSERT_LT(keys.frames[n - 1], keys.frames[n]) << frames;
  }
}

TEST(KeyFrames, RejectsADanceShorterThanItsKeyCount) {
  EXPECT_THROW(key_frames(std::vector<int>{0, 2}, 3), Error);
}

}  // namespace
}  // namespace dancepro::augment
