#include "dancepro/augment/manifest_reader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/augment/manifest.hpp"
#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

using nlohmann::json;

const std::filesystem::path kSharedValManifest = test::shared_dir() / "data/amateur_val/manifest.json";

// One item with every field the reader needs, as `augment` writes it.
json complete_item(const std::string& name = "a_1") {
  return {{"name", name},         {"k", 1},          {"bvh", name + ".bvh"},
          {"professional", "a"},  {"professional_bvh", "pro/a.bvh"},
          {"song", "mA0"},        {"song_file", "music/mA0.mp3"},
          {"frames", 480},        {"fps", 60},       {"gt_index", name + ".gt_index.npy"},
          {"keypoints", {0, 200, 479}},               {"keypoint_shifts", {0, 1.5, 0}},
          {"keypoint_weights", {{1, 1}, {0.5, 1.25}, {1, 1}}}};
}

json complete_manifest(json items) {
  return {{"schema", "amateur_val"},
          {"version", 1},
          {"weighted_joints", {{"limb", {1}}, {"spine", {0}}}},
          {"items", std::move(items)}};
}

std::filesystem::path manifest_file(const json& manifest) {
  const auto file = test::output_dir("manifest_reader") / "manifest.json";
  std::ofstream(file) << manifest.dump(1);
  return file;
}

// The message of the error read_manifest throws for `manifest`; fails the test if it throws
// none, or one that does not name the file.
std::string refusal_of(const json& manifest) {
  const auto file = manifest_file(manifest);
  try {
    read_manifest(file);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.message();
  }
  ADD_FAILURE() << "accepted " << manifest.dump();
  return {};
}

TEST(ReadManifest, ReadsTheSharedAmateurValSet) {
  const ManifestFile m = read_manifest(kSharedValManifest);
  EXPECT_EQ(m.schema, "amateur_val");
  EXPECT_EQ(m.version, 1);
  EXPECT_FALSE(m.config.has_value());  // the authors' generator stores none
  EXPECT_EQ(m.limb_joints, (std::vector<int>{3, 4, 5, 8, 9, 10, 19, 20, 21, 24, 25, 26}));
  EXPECT_EQ(m.spine_joints, (std::vector<int>{12, 13, 15, 16}));
  ASSERT_EQ(m.items.size(), 80u);
  const ManifestEntry& first = m.items.front();
  EXPECT_EQ(first.name, "gLH_sBM_cAll_d17_mLH4_ch01_1");
  EXPECT_EQ(first.copy, 1);
  EXPECT_EQ(first.professional, "gLH_sBM_cAll_d17_mLH4_ch01");
  EXPECT_EQ(first.frames, 480);
  EXPECT_EQ(first.fps, 60.0);
  EXPECT_EQ(first.song, "mLH4");
  ASSERT_TRUE(first.song_file.has_value());
  EXPECT_EQ(first.keypoint_shifts.size(), first.keypoints.size());
  ASSERT_EQ(first.keypoint_weights.size(), first.keypoints.size());
  EXPECT_EQ(first.keypoint_weights.front().size(), 27u);  // every joint of the authors' skeleton
}

// The writer and the reader agree: what format_manifest writes reads back field for field.
TEST(ReadManifest, ReadsBackWhatFormatManifestWrites) {
  const auto out = test::output_dir("manifest_reader_written");
  ManifestItem item;
  item.input.name = "gBR_sBM_cAll_d04_mBR0_ch01";
  item.input.bvh = out / "pro/gBR_sBM_cAll_d04_mBR0_ch01.bvh";
  item.input.song = "mBR0";
  item.input.song_file = out / "music/mBR0.mp3";
  item.copy = 2;
  item.frames = 720;
  item.joint_names = {"Hips", "LeftLeg", "Spine"};
  item.classes = {BoneClass::Fixed, BoneClass::Limb, BoneClass::Spine};
  item.keys = {{0, 100, 400, 719}, true};
  item.key_weights = {1, 1, 1, 0.5, 0.75, 1.25, 2, 2, 2, 1, 1, 1};
  item.shifts = {0, 12.5, -40, 0};
  ManifestContext context;
  context.out_dir = out;
  {
    std::ofstream(out / "manifest.json") << format_manifest(context, std::vector<ManifestItem>{item}, {});
  }
  const ManifestFile m = read_manifest(out / "manifest.json");
  ASSERT_TRUE(m.config.has_value());
  EXPECT_EQ(*m.config, io::dump_config(augment_config_schema(context.config), false));
  EXPECT_EQ(m.limb_joints, std::vector<int>{1});
  EXPECT_EQ(m.spine_joints, std::vector<int>{2});
  ASSERT_EQ(m.items.size(), 1u);
  const ManifestEntry& e = m.items[0];
  EXPECT_EQ(e.name, "gBR_sBM_cAll_d04_mBR0_ch01_2");
  EXPECT_EQ(e.copy, 2);
  EXPECT_EQ(e.bvh, "gBR_sBM_cAll_d04_mBR0_ch01_2.bvh");
  EXPECT_EQ(e.professional, "gBR_sBM_cAll_d04_mBR0_ch01");
  EXPECT_EQ(e.professional_bvh, "pro/gBR_sBM_cAll_d04_mBR0_ch01.bvh");
  EXPECT_EQ(e.song, "mBR0");
  EXPECT_EQ(e.song_file, "music/mBR0.mp3");
  EXPECT_EQ(e.frames, 720);
  EXPECT_EQ(e.gt_index, "gBR_sBM_cAll_d04_mBR0_ch01_2.gt_index.npy");
  EXPECT_EQ(e.keypoints, (std::vector<int>{0, 100, 400, 719}));
  // Binary fractions: exact through the writer's rounding to 6 decimals.
  EXPECT_EQ(e.keypoint_shifts, (std::vector<double>{0, 12.5, -40, 0}));
  EXPECT_EQ(e.keypoint_weights[1], (std::vector<double>{0.5, 0.75, 1.25}));
}

TEST(ReadManifest, ANullOrAbsentSongMeansNone) {
  json item = complete_item();
  item["song"] = nullptr;
  item.erase("song_file");
  const ManifestFile m = read_manifest(manifest_file(complete_manifest(json::array({item}))));
  EXPECT_FALSE(m.items[0].song.has_value());
  EXPECT_FALSE(m.items[0].song_file.has_value());
}

// eval once read any schema and the training sets only "amateur_val": both refuse it now.
TEST(ReadManifest, RefusesAnotherSchema) {
  json m = complete_manifest(json::array({complete_item()}));
  m["schema"] = "x";
  EXPECT_EQ(refusal_of(m), "not an augment manifest: schema 'x', expected 'amateur_val'");
}

TEST(ReadManifest, RefusesAnUnsupportedVersion) {
  json m = complete_manifest(json::array({complete_item()}));
  m["version"] = 2;
  EXPECT_EQ(refusal_of(m), "manifest version 2 is not supported (expected 1)");
}

TEST(ReadManifest, NamesTheItemOfAMissingField) {
  json item = complete_item();
  item.erase("professional");
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): missing 'professional'");
  item = complete_item();
  item.erase("keypoint_weights");
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): missing 'keypoint_weights'");
}

TEST(ReadManifest, RefusesMistypedFields) {
  json item = complete_item();
  item["frames"] = 2;
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): 'frames' must be an integer ≥ 3");
  item = complete_item();
  item["fps"] = "sixty";
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): 'fps' must be a positive number");
  item = complete_item();
  item["keypoints"] = {0, "200", 479};
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): 'keypoints' must be a list of integers");
}

TEST(ReadManifest, RefusesKeyPointFieldsOfDifferentCounts) {
  json item = complete_item();
  item["keypoint_shifts"] = {0, 0};
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))),
            "items[0] (a_1): keypoints, shifts and weights differ in count (3, 2, 3)");
  item = complete_item();
  item["keypoint_weights"][1] = {1};
  EXPECT_EQ(refusal_of(complete_manifest(json::array({item}))), "items[0] (a_1): 'keypoint_weights' rows differ in length (2 and 1)");
}

TEST(ReadManifest, RefusesDuplicateNamesAndNoItems) {
  EXPECT_EQ(refusal_of(complete_manifest(json::array({complete_item(), complete_item()}))), "items[1] (a_1): duplicate name");
  EXPECT_EQ(refusal_of(complete_manifest(json::array())), "'items' must be a non-empty list");
}

TEST(ReadManifest, RefusesAManifestWithoutWeightedJoints) {
  json m = complete_manifest(json::array({complete_item()}));
  m.erase("weighted_joints");
  EXPECT_EQ(refusal_of(m), "manifest: missing 'weighted_joints'");
}

TEST(ReadManifest, RefusesMalformedJsonAndAMissingFile) {
  const auto dir = test::output_dir("manifest_reader");
  std::ofstream(dir / "broken.json") << R"({"schema": )";
  EXPECT_THROW(read_manifest(dir / "broken.json"), Error);
  try {
    read_manifest(dir / "absent.json");
    FAIL() << "read a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "absent.json").string());
    EXPECT_EQ(e.message(), "cannot open the manifest");
  }
}

}  // namespace
}  // namespace dancepro::augment
