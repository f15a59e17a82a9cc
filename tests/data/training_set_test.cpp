#include "dancepro/data/training_set.hpp"

#include <gtest/gtest.h>

#include <set>
#include <algorithm>

#include "amateur_val_set.hpp"
#include "support/amateur_val.hpp"
#include "dancepro/data/song_features.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/motion_features.hpp"
#include "support/float_tolerance.hpp"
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
  // Tolerance: the set keeps directions and the root in float32 (u of each component), so its
  // positions differ from the double FK's by at most u · (|root| + the chain's bone lengths,
  // ≤ their sum); a feature is a step |Δp| (two positions) over the largest step, or a change of
  // steps (four positions) over the largest change: 4δ / min(max step, max change), plus the
  // float32 rounding of the stored feature (u, features lie in [0, 1]).
  const std::vector<Eigen::Vector3d> p = motion::select_canonical(motion::global_positions(m), m.joint_count(),
                                                                  motion::kAistppCanonicalJoints);
  double root = 0, bones = 0, max_step = 0, max_change = 0;
  for (const float length : one.professionals[one.amateurs[0].professional].bone_lengths) bones += length;
  const std::size_t joints = motion::kCanonicalJointCount;
  for (std::size_t t = 0; t < p.size() / joints; ++t) {
    root = std::max(root, p[t * joints].cwiseAbs().maxCoeff());
    for (std::size_t j = 0; t >= 1 && j < joints; ++j) {
      const Eigen::Vector3d step = (p[t * joints + j] - p[(t - 1) * joints + j]).cwiseAbs();
      max_step = std::max(max_step, step.maxCoeff());
      if (t >= 2) {
        const Eigen::Vector3d before = (p[(t - 1) * joints + j] - p[(t - 2) * joints + j]).cwiseAbs();
        max_change = std::max(max_change, (step - before).cwiseAbs().maxCoeff());
      }
    }
  }
  const double delta = test::kFloat32Roundoff * (root + bones);
  EXPECT_LT(worst, 4 * delta / std::min(max_step, max_change) + test::kFloat32Roundoff);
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

TEST(TrainingSet, ProfessionalCopiesAreTheDancesTimedAsThemselves) {
  DanceSet set = synthetic::dance_set({100, 130}, 2, 8);
  add_professional_copies(set);
  ASSERT_EQ(set.amateurs.size(), 6u);
  const TrainingSet prepared = prepare_training_set(set, 1);
  for (int p = 0; p < 2; ++p) {
    const AmateurCopy& copy = prepared.dances.amateurs[4 + p];
    const ProfessionalDance& pro = prepared.dances.professionals[p];
    EXPECT_EQ(copy.name, pro.name + "_0");
    EXPECT_EQ(copy.professional, p);
    EXPECT_EQ(copy.copy, 0);
    EXPECT_EQ(copy.directions, pro.directions);
    EXPECT_EQ(copy.root_positions, pro.root_positions);
    // The identity alignment: every music frame matched to its own frame with weight 1.
    const SparseAlignment& w = prepared.gt_alignment[4 + p];
    ASSERT_EQ(w.entries.size(), static_cast<std::size_t>(pro.frames));
    for (const AlignmentEntry& e : w.entries) {
      EXPECT_EQ(e.row, e.col);
      EXPECT_EQ(e.weight, 1.0f);
    }
  }
  EXPECT_THROW(add_professional_copies(set), Error);  // once only
}

}  // namespace
}  // namespace dancepro::data
