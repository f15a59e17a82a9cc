// `eval --feedback`'s library half on amateur copies of the validation split whose "enhanced"
// versions are their professionals, aligned by their ground truth: the path's offsets are then
// the ground truth's lateness.
#include "dancepro/pipeline/feedback_set.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "feedback_dances.hpp"
#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

struct ProfessionalSet {
  eval::AmateurManifest manifest;
  eval::PositionSet input, enhanced;
};

// The first two amateur copies (one song), and the same set with each copy replaced by its
// professional and aligned by its gt_index.
const ProfessionalSet& professional_set() {
  static const ProfessionalSet set = [] {
    ProfessionalSet s;
    const auto dir = test::output_dir("feedback_set");
    s.manifest = eval::read_amateur_manifest(testing::small_amateur_manifest(dir, 2), test::amateur_val_bvh_dir());
    eval::PositionSetOptions options;
    options.music_beats = true;
    s.input = eval::load_position_set(s.manifest, options);
    s.enhanced = s.input;
    for (eval::AmateurDanceData& dance : s.enhanced.amateurs) {
      dance.positions = s.input.professionals[dance.professional];
      dance.alignment = dance.gt_index;
    }
    return s;
  }();
  return set;
}

TEST(FeedbackSet, ThePathsOffsetsAreTheGroundTruthsLateness) {
  const ProfessionalSet& s = professional_set();
  const std::vector<DanceFeedback> feedback = set_feedback(s.input, s.enhanced);
  ASSERT_EQ(feedback.size(), 2u);
  for (std::size_t i = 0; i < feedback.size(); ++i) {
    const eval::AmateurDanceData& dance = s.input.amateurs[i];
    ASSERT_FALSE(feedback[i].beats.empty());
    for (const FeedbackBeat& b : feedback[i].beats) {
      ASSERT_TRUE(b.before_ms);
      // At 60 fps m̂ is gt_index itself: the offset is (gt(b) − b) · 1000 / 60.
      EXPECT_DOUBLE_EQ(*b.before_ms, (dance.gt_index[static_cast<std::size_t>(b.frame)] - b.frame) * (1000 / 60.0))
          << b.frame;
    }
    EXPECT_DOUBLE_EQ(feedback[i].duration_s, static_cast<double>(dance.positions.frames) / dance.positions.fps);
    EXPECT_EQ(feedback[i].limbs.size(), kFeedbackLimbs.size());
  }
}

TEST(FeedbackSet, TheSummaryPoolsTheBeatsOfEveryDance) {
  const ProfessionalSet& s = professional_set();
  const std::vector<DanceFeedback> feedback = set_feedback(s.input, s.enhanced);
  const nlohmann::json j = nlohmann::json::parse(feedback_set_json(s.manifest, feedback));
  EXPECT_EQ(j["schema"], "dancepro.feedback_set");
  EXPECT_EQ(j["dances"], 2);
  std::vector<FeedbackBeat> pooled;
  for (const DanceFeedback& f : feedback) pooled.insert(pooled.end(), f.beats.begin(), f.beats.end());
  const TimingSummary before = summarize_feedback(pooled, FeedbackColumn::Before);
  EXPECT_EQ(j["summary"]["beats"], pooled.size());
  // Written to 0.01 ms.
  EXPECT_NEAR(j["summary"]["before"]["mean_abs_ms"].get<double>(), before.mean_abs_ms, 0.005);
  ASSERT_EQ(j["items"].size(), 2u);
  EXPECT_EQ(j["items"][1]["name"], s.manifest.dances[1].name);
  EXPECT_EQ(j["items"][1]["feedback"], s.manifest.dances[1].name + ".feedback.json");
  EXPECT_NEAR(j["items"][1]["before"]["mean_abs_ms"].get<double>(), feedback[1].before.mean_abs_ms, 0.005);
  ASSERT_EQ(j["limbs"].size(), kFeedbackLimbs.size());
  EXPECT_GT(j["limbs"][0]["ratio"].get<double>(), 0);
}

TEST(FeedbackSet, WritesAFilePerDanceAndTheSummary) {
  const ProfessionalSet& s = professional_set();
  const auto dir = test::output_dir("feedback_set_files") / "out";
  write_set_feedback(dir, s.manifest, set_feedback(s.input, s.enhanced));
  for (const eval::AmateurDance& item : s.manifest.dances) {
    const nlohmann::json f = nlohmann::json::parse(std::ifstream(dir / (item.name + ".feedback.json")));
    EXPECT_EQ(f["schema"], "dancepro.feedback");
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "feedback_set.json"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 3);
}

TEST(FeedbackSet, NeedsTheSongsBeats) {
  ProfessionalSet s = professional_set();
  s.input.has_music_beats = false;
  EXPECT_THROW(set_feedback(s.input, s.enhanced), Error);
  s = professional_set();
  s.enhanced.amateurs.pop_back();
  EXPECT_THROW(set_feedback(s.input, s.enhanced), Error);
}

}  // namespace
}  // namespace dancepro::pipeline
