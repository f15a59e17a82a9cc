#include "dancepro/augment/manifest.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

ManifestItem example_item() {
  ManifestItem item;
  item.input.name = "gBR_sBM_cAll_d04_mBR0_ch01";
  item.input.bvh = test::shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh";
  item.input.song = "mBR0";
  item.input.song_file = test::shared_dir() / "data/aistpp/music/mBR0.mp3";
  item.input.split_index = 3;
  item.copy = 2;
  item.seed = 0xfedcba9876543210ULL;
  item.frames = 720;
  item.joint_names = {"Hips", "LeftLeg", "Spine"};
  item.classes = {BoneClass::Fixed, BoneClass::Limb, BoneClass::Spine};
  item.beats = {0, 100, 400, 719};
  item.keys = {{0, 100, 400, 719}, true};
  item.key_weights = {0.1234567, 1, 1, 2, 2, 2, 0.3, 0.3, 0.3, 1, 1, 1};
  item.shifts = {0, 12.3456789, -40, 0};
  return item;
}

nlohmann::json format(const std::vector<ManifestItem>& items, const std::vector<SkippedInput>& skipped,
                      const std::filesystem::path& out_dir) {
  ManifestContext context;
  context.out_dir = out_dir;
  context.seed = 42;
  context.copies = 4;
  return nlohmann::json::parse(format_manifest(context, items, skipped));
}

TEST(AmateurStem, IsNameUnderscoreCopy) { EXPECT_EQ(amateur_stem("a_b", 3), "a_b_3"); }

TEST(FormatManifest, FollowsTheAmateurValSchema) {
  const auto out = test::output_dir("manifest");
  const auto m = format({example_item()}, {}, out);
  EXPECT_EQ(m["schema"], "amateur_val");
  EXPECT_EQ(m["version"], 1);
  EXPECT_EQ(m["seed"], 42);
  EXPECT_EQ(m["copies"], 4);
  EXPECT_EQ(m["dancepro_version"], DANCEPRO_VERSION);
  EXPECT_EQ(m["parameters"]["beat_pad"], 180);
  EXPECT_EQ(m["joints"], (std::vector<std::string>{"Hips", "LeftLeg", "Spine"}));
  EXPECT_EQ(m["weighted_joints"]["limb"], std::vector<int>{1});
  EXPECT_EQ(m["weighted_joints"]["spine"], std::vector<int>{2});
  const auto& item = m["items"][0];
  for (const char* key : {"name", "k", "bvh", "professional", "professional_bvh", "song", "song_file",
                          "frames", "fps", "gt_index", "seed", "split_index", "kinematic_beats",
                          "keypoints", "keypoint_shifts", "keypoint_weights"})
    EXPECT_TRUE(item.contains(key)) << key;
  EXPECT_EQ(item["name"], "gBR_sBM_cAll_d04_mBR0_ch01_2");
  EXPECT_EQ(item["bvh"], "gBR_sBM_cAll_d04_mBR0_ch01_2.bvh");
  EXPECT_EQ(item["gt_index"], "gBR_sBM_cAll_d04_mBR0_ch01_2.gt_index.npy");
  EXPECT_EQ(item["seed"].get<std::uint64_t>(), 0xfedcba9876543210ULL);
  EXPECT_EQ(item["split_index"], 3);
  EXPECT_FALSE(item.contains("joints"));  // the same skeleton as the top level
}

TEST(FormatManifest, RoundsWeightsAndShiftsToSixDecimals) {
  const auto m = format({example_item()}, {}, test::output_dir("manifest"));
  const auto& item = m["items"][0];
  EXPECT_EQ(item["keypoint_weights"].size(), 4u);
  EXPECT_EQ(item["keypoint_weights"][0].size(), 3u);
  EXPECT_EQ(item["keypoint_weights"][0][0].get<double>(), 0.123457);
  EXPECT_EQ(item["keypoint_shifts"][1].get<double>(), 12.345679);
}

TEST(FormatManifest, PathsAreRelativeToTheOutputFolder) {
  const auto out = test::output_dir("manifest");
  const auto m = format({example_item()}, {}, out);
  const auto resolved = std::filesystem::weakly_canonical(
      out / m["items"][0]["professional_bvh"].get<std::string>());
  EXPECT_EQ(resolved, std::filesystem::weakly_canonical(example_item().input.bvh));
  EXPECT_TRUE(std::filesystem::path(m["items"][0]["song_file"].get<std::string>()).is_relative());
}

TEST(FormatManifest, ListsSkippedInputsWithTheirReasons) {
  const auto m = format({}, {{"short_dance", "3 frames: too short for 4 key points"}},
                        test::output_dir("manifest"));
  EXPECT_TRUE(m["items"].empty());
  ASSERT_EQ(m["skipped"].size(), 1u);
  EXPECT_EQ(m["skipped"][0]["name"], "short_dance");
  EXPECT_EQ(m["skipped"][0]["reason"], "3 frames: too short for 4 key points");
}

TEST(FormatManifest, StoresTheResolvedConfig) {
  const auto m = format({example_item()}, {}, test::output_dir("manifest"));
  AugmentConfig loaded;
  const auto dir = test::output_dir("config");
  {
    std::ofstream(dir / "c.yaml") << m["config"].get<std::string>();
  }
  io::load_config(augment_config_schema(loaded), dir / "c.yaml", {});
  EXPECT_EQ(loaded.keys.spacing, 180);
  EXPECT_EQ(loaded.quirks, "dancepro");
}

}  // namespace
}  // namespace dancepro::augment
