#include "dancepro/data/training_set.hpp"

#include <gtest/gtest.h>

#include <set>

#include "amateur_val_set.hpp"
#include "support/amateur_val.hpp"
#include "dancepro/data/music_features.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/motion_features.hpp"
#include "support/test_paths.hpp"
#include "synthetic_dances.hpp"

namespace dancepro::data {
namespace {

// MotionEnc features made from a copy's directions and root equal those of its BVH's FK.
TEST(TrainingSet, MotionFeaturesEqualThoseOfTheBvhsForwardKinematics) {
  DanceSet one = testing_data::amateur_val_set();
  one.amateurs.resize(1);
  const std::string name = one.amateurs[0].name;
  const TrainingSet set = prepare_training_set(one, 1);
  const motion::Motion m = motion::motion_from_bvh(
      motion::read_bvh(test::amateur_val_bvh_dir() / (name + ".bvh")));
  const auto expected = motion::motion_features(
      motion::select_canonical(motion::global_positions(m), m.joint_count(), motion::kAistppCanonicalJoints));
  ASSERT_EQ(set.motion_features[0].size(), expected.size());
  double worst = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) worst = std::max(worst, std::abs(set.motion_features[0][i] - expected[i]));
  EXPECT_LT(worst, 1e-4);  // features lie in [0, 1]; the difference is float32 rounding
}

TEST(TrainingSet, MusicIsTheDancesCutOfItsSong) {
  const DanceSet set = synthetic::dance_set({200, 333}, 1, 4);
  const TrainingSet prepared = prepare_training_set(set, 1);
  for (int p = 0; p < 2; ++p)
    EXPECT_EQ(prepared.music[p], dance_music_features(set.songs[p], set.professionals[p].frames, set.music_preset));
}

TEST(TrainingSet, RecipeCopiesAreMadeWhilePreparing) {
  DanceSet set = synthetic::dance_set({300}, 2, 5);
  const auto made = set.amateurs[1].directions;
  for (auto& a : set.amateurs) a.directions.clear(), a.root_positions.clear();
  const TrainingSet prepared = prepare_training_set(set, 2);
  EXPECT_EQ(prepared.dances.amateurs[1].directions, made);
  EXPECT_EQ(prepared.gt_alignment[1].frames, 300);
}

TEST(TrainingSet, SubsetSpreadsOverTheSetAndKeepsTheLowestCopies) {
  const DanceSet set = synthetic::dance_set({100, 110, 120, 130, 140, 150}, 4, 6);
  const DanceSet sub = select_subset(set, 3, 2);
  ASSERT_EQ(sub.professionals.size(), 3u);
  EXPECT_EQ(sub.professionals[0].name, set.professionals[0].name);
  EXPECT_EQ(sub.professionals[1].name, set.professionals[2].name);
  EXPECT_EQ(sub.professionals[2].name, set.professionals[4].name);
  ASSERT_EQ(sub.amateurs.size(), 6u);
  for (const auto& a : sub.amateurs) {
    EXPECT_LE(a.copy, 2);
    EXPECT_EQ(sub.professionals[a.professional].frames, static_cast<int>(a.gt_index.size()));
  }
  std::set<std::string> songs;
  for (const auto& s : sub.songs) songs.insert(s.song);
  EXPECT_EQ(songs.size(), 3u);  // the unused songs are dropped
  EXPECT_EQ(select_subset(set, 0, 0).amateurs.size(), 24u);
}

}  // namespace
}  // namespace dancepro::data
