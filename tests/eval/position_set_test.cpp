#include "dancepro/eval/position_set.hpp"

#include <gtest/gtest.h>

#include "support/amateur_val.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

AmateurManifest first_dances(std::size_t count) {
  AmateurManifest m = read_amateur_manifest(test::amateur_val_folder() / "manifest.json", test::amateur_val_bvh_dir());
  m.dances.resize(count);
  return m;
}

TEST(PositionSet, LoadsEachProfessionalOnceWithTheCanonicalJoints) {
  // The first 22 items are copy 1 of the 20 val dances and two of copy 2, whose professionals
  // are already loaded.
  const AmateurManifest manifest = first_dances(22);
  const PositionSet set = load_position_set(manifest);
  EXPECT_EQ(set.joint_map, "aistpp");
  ASSERT_EQ(set.amateurs.size(), 22u);
  EXPECT_EQ(set.professionals.size(), 20u);
  EXPECT_EQ(set.amateurs[20].professional, set.amateurs[0].professional);
  const DancePositions& first = set.amateurs[0].positions;
  EXPECT_EQ(first.name, manifest.dances[0].name);
  EXPECT_EQ(first.frames, 480);
  EXPECT_EQ(first.global.size(), 480u * 27);
  EXPECT_EQ(first.canonical, motion::kAistppCanonicalJoints);
  EXPECT_EQ(set.amateurs[0].gt_index.size(), 480u);
  EXPECT_EQ(set.professionals[set.amateurs[0].professional].name, manifest.dances[0].professional);
}

TEST(PositionSet, RootCentredPositionsAreTheMotionModulesRootRelativeOnes) {
  const PositionSet set = load_position_set(first_dances(2));
  const DancePositions& dance = set.amateurs[1].positions;
  const auto expected = motion::root_relative_positions(motion::motion_from_bvh(motion::read_bvh(dance.bvh)));
  const auto positions = root_centred(dance);
  ASSERT_EQ(positions.size(), expected.size());
  double largest = 0;
  for (std::size_t k = 0; k < positions.size(); ++k) largest = std::max(largest, (positions[k] - expected[k]).norm());
  EXPECT_LT(largest, 1e-12);
}

TEST(PositionSet, UsesTheNamedJointMap) {
  PositionSetOptions options;
  options.joint_map = "aistpp";
  EXPECT_EQ(load_position_set(first_dances(2), options).joint_map, "aistpp");
  options.joint_map = "no_such_map";
  EXPECT_THROW(load_position_set(first_dances(2), options), Error);
}

TEST(PositionSet, SongBeatsAreTheGoldenBeatsOfTheExactPreset) {
  if (!audio::have_decoder()) GTEST_SKIP() << "built without an audio decoder";
  const auto song = dancepro::test::shared_dir() / "data" / "aistpp" / "music" / "mBR0.mp3";
  const auto golden = io::read_npy(dancepro::test::shared_dir() / "golden" / "audio" / "mBR0.exact.beats.npy");
  const std::vector<std::int64_t> expected = golden.to<std::int64_t>();
  const std::vector<int> beats = song_beat_frames(song, 60);
  EXPECT_EQ(std::vector<std::int64_t>(beats.begin(), beats.end()), expected);
}

TEST(PositionSet, LoadsTheBeatsOfEachDancesSongOnRequest) {
  if (!audio::have_decoder()) GTEST_SKIP() << "built without an audio decoder";
  // Items 4 and 5 both dance to mBR0: its beats are tracked once and given to both.
  AmateurManifest m = first_dances(6);
  m.dances.erase(m.dances.begin(), m.dances.begin() + 4);
  PositionSetOptions options;
  options.music_beats = true;
  const PositionSet set = load_position_set(m, options);
  EXPECT_TRUE(set.has_music_beats);
  EXPECT_EQ(set.amateurs[0].music_beats, song_beat_frames(m.dances[0].song_file, 60));
  EXPECT_EQ(set.amateurs[1].music_beats, set.amateurs[0].music_beats);
  EXPECT_FALSE(load_position_set(m).has_music_beats);
}

TEST(PositionSet, RejectsAFrameCountThatDisagreesWithTheManifest) {
  AmateurManifest m = first_dances(2);
  m.dances[1].frames += 1;
  try {
    load_position_set(m);
    FAIL() << "accepted a wrong frame count";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(m.dances[1].name), std::string::npos) << e.what();
  }
}

TEST(PositionSet, RejectsAMissingBvhOrGroundTruth) {
  AmateurManifest m = first_dances(2);
  m.dances[1].bvh = test::amateur_val_bvh_dir() / "absent.bvh";
  EXPECT_THROW(load_position_set(m), Error);
  m = first_dances(2);
  m.dances[0].gt_index = m.dances[1].gt_index.parent_path() / "absent.npy";
  EXPECT_THROW(load_position_set(m), Error);
}

TEST(PositionSet, RejectsGroundTruthOfTheWrongLength) {
  AmateurManifest m = first_dances(3);
  m.dances[0].gt_index = m.dances[2].gt_index;  // 576 music frames for a 480-frame dance
  EXPECT_THROW(load_position_set(m), Error);
}

}  // namespace
}  // namespace dancepro::eval
