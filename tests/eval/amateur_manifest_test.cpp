#include "dancepro/eval/amateur_manifest.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

const std::filesystem::path kSharedManifest = test::shared_dir() / "data" / "amateur_val" / "manifest.json";

std::filesystem::path write_manifest(const std::string& text) {
  const auto file = test::output_dir("manifest") / "manifest.json";
  std::ofstream(file) << text;
  return file;
}

// A complete item (augment/manifest_reader.hpp's rules) and the manifest around items.
constexpr const char* kItem =
    R"({"name": "a_1", "k": 1, "bvh": "a_1.bvh", "professional": "a", "professional_bvh": "pro/a.bvh",
        "gt_index": "a_1.gt_index.npy", "frames": 480, "fps": 60, "keypoints": [0, 479],
        "keypoint_shifts": [0, 0], "keypoint_weights": [[1], [1]]})";

std::string manifest_of(const std::string& items, const std::string& schema = "amateur_val", int version = 1) {
  return R"({"schema": ")" + schema + R"(", "version": )" + std::to_string(version) +
         R"(, "weighted_joints": {"limb": [], "spine": []}, "items": [)" + items + "]}";
}

TEST(AmateurManifest, ReadsTheSharedAmateurValSet) {
  const AmateurManifest m = read_amateur_manifest(kSharedManifest, "/amateurs");
  EXPECT_EQ(m.schema, "amateur_val");
  EXPECT_EQ(m.version, 1);
  ASSERT_EQ(m.dances.size(), 80u);
  const AmateurDance& first = m.dances.front();
  EXPECT_EQ(first.name, "gLH_sBM_cAll_d17_mLH4_ch01_1");
  EXPECT_EQ(first.bvh, std::filesystem::path("/amateurs/gLH_sBM_cAll_d17_mLH4_ch01_1.bvh"));
  EXPECT_EQ(first.professional, "gLH_sBM_cAll_d17_mLH4_ch01");
  EXPECT_TRUE(std::filesystem::exists(first.professional_bvh)) << first.professional_bvh;
  EXPECT_TRUE(std::filesystem::exists(first.gt_index)) << first.gt_index;
  EXPECT_TRUE(std::filesystem::exists(first.song_file)) << first.song_file;
  EXPECT_EQ(first.frames, 480);
  EXPECT_EQ(first.fps, 60.0);
}

TEST(AmateurManifest, AmateurBvhsDefaultToTheManifestFolder) {
  const auto file = write_manifest(manifest_of(kItem));
  const AmateurManifest m = read_amateur_manifest(file);
  EXPECT_EQ(m.dances[0].bvh, file.parent_path() / "a_1.bvh");
  EXPECT_EQ(m.dances[0].professional_bvh, file.parent_path() / "pro/a.bvh");
  EXPECT_TRUE(m.dances[0].song_file.empty());
}

TEST(AmateurManifest, ANullSongMeansNoSong) {
  std::string item = kItem;
  item.insert(item.rfind('}'), R"(, "song_file": null)");
  const auto file = write_manifest(manifest_of(item));
  EXPECT_TRUE(read_amateur_manifest(file).dances[0].song_file.empty());
}

TEST(AmateurManifest, RejectsAMissingField) {
  const auto file = write_manifest(manifest_of(R"({"name": "a_1", "bvh": "a_1.bvh", "frames": 480, "fps": 60})"));
  try {
    read_amateur_manifest(file);
    FAIL() << "accepted an item without professional";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("items[0] (a_1): missing 'professional'"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), file.string());
  }
}

TEST(AmateurManifest, RejectsAnUnsupportedVersion) {
  const auto file = write_manifest(manifest_of(kItem, "amateur_val", 2));
  EXPECT_THROW(read_amateur_manifest(file), Error);
}

// The training sets (data/augment_output) refused a manifest of another schema that eval read;
// both take the rules of augment's reader now.
TEST(AmateurManifest, RejectsAManifestOfAnotherSchema) {
  const auto file = write_manifest(manifest_of(kItem, "x"));
  try {
    read_amateur_manifest(file);
    FAIL() << "accepted schema 'x'";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(e.message().find("schema 'x'"), std::string::npos) << e.what();
  }
}

// ... and one whose copies lack their recipes, which the training sets need.
TEST(AmateurManifest, RejectsAnItemWithoutItsKeyPoints) {
  std::string item = kItem;
  const std::string keypoints = R"("keypoints": [0, 479],)";
  item.erase(item.find(keypoints), keypoints.size());
  try {
    read_amateur_manifest(write_manifest(manifest_of(item)));
    FAIL() << "accepted an item without keypoints";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("items[0] (a_1): missing 'keypoints'"), std::string::npos) << e.what();
  }
}

TEST(AmateurManifest, RejectsDuplicateNamesAndNoItems) {
  EXPECT_THROW(read_amateur_manifest(write_manifest(manifest_of(std::string(kItem) + "," + kItem))), Error);
  EXPECT_THROW(read_amateur_manifest(write_manifest(manifest_of(""))), Error);
}

TEST(AmateurManifest, RejectsMalformedJsonAndAMissingFile) {
  EXPECT_THROW(read_amateur_manifest(write_manifest(R"({"schema": )")), Error);
  EXPECT_THROW(read_amateur_manifest(test::output_dir("manifest") / "absent.json"), Error);
}

}  // namespace
}  // namespace dancepro::eval
