#include "dancepro/data/dance_set.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "synthetic_dances.hpp"

namespace dancepro::data {
namespace {

TEST(DanceSet, FindsSongsAndDancesByName) {
  const DanceSet set = synthetic::dance_set({100, 120}, 1, 1);
  EXPECT_EQ(set.find_song(set.professionals[1].song), 1);
  EXPECT_EQ(set.find_professional(set.professionals[1].name), 1);
  EXPECT_EQ(set.find_song("mZZ9"), -1);
  EXPECT_EQ(set.find_professional("nobody"), -1);
}

TEST(DanceSet, BonesStartAtTheirCanonicalParents) {
  // Bone b ends at canonical joint b + 1; its start is an earlier joint (parents come first).
  for (int b = 0; b < kBoneCount; ++b) EXPECT_LE(kBoneParentJoint[b], b);
  EXPECT_EQ(kBoneParentJoint[12], 10);  // left clavicle: spine1 → left_arm
}

TEST(DanceSet, AppendingKeepsCopiesWithTheirDancesAndSongsOnce) {
  DanceSet a = synthetic::dance_set({100, 120}, 2, 1);
  DanceSet b = synthetic::dance_set({90}, 3, 2);  // its song has the name of a's first song
  b.professionals[0].name += "_other";
  const std::string moved = b.professionals[0].name;
  append_set(a, b);
  EXPECT_EQ(a.professionals.size(), 3u);
  EXPECT_EQ(a.songs.size(), 2u);
  ASSERT_EQ(a.amateurs.size(), 7u);
  EXPECT_EQ(a.professionals[a.amateurs[6].professional].name, moved);
  EXPECT_THROW(append_set(a, synthetic::dance_set({100}, 1, 1)), Error);  // the same dance again
}

}  // namespace
}  // namespace dancepro::data
