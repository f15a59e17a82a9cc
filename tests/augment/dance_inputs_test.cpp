#include "dancepro/augment/dance_inputs.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "shared_inputs.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

namespace fs = std::filesystem;

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

const fs::path kMusic = test::shared_dir() / "data/aistpp/music";

InputSources from_split(const fs::path& split, const fs::path& music_dir = {}) {
  InputSources s;
  s.split = split;
  s.bvh_dir = professional_bvh_dir();
  s.music_dir = music_dir;
  return s;
}

InputSources from_folder(const fs::path& dir, const fs::path& music_dir = {},
                         const fs::path& song_map = {}) {
  InputSources s;
  s.input_dir = dir;
  s.music_dir = music_dir;
  s.song_map = song_map;
  return s;
}

TEST(AistppSongId, IsTheSecondToLastField) {
  EXPECT_EQ(aistpp_song_id("gBR_sBM_cAll_d04_mBR0_ch01"), "mBR0");
  EXPECT_EQ(aistpp_song_id("a_b"), "a");
  EXPECT_EQ(aistpp_song_id("dance"), "");
}

TEST(ListDances, ANameThatIsNotUtf8IsSkippedWithItsBytesEscaped) {
  // Issue 16, defect 3: caf\xe9.bvh (Latin-1) ended the run with a JSON type error, after its
  // copies were written. It cannot be named in manifest.json, so it is skipped, and said so.
  const auto dir = test::output_dir("latin1");
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "caf\xe9.bvh");
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "cafe.bvh");
  const auto list = list_dances(from_folder(dir));
  ASSERT_EQ(list.dances.size(), 1u);
  EXPECT_EQ(list.dances[0].name, "cafe");
  ASSERT_EQ(list.skipped.size(), 1u);
  EXPECT_EQ(list.skipped[0].name, "caf\\xE9");
  EXPECT_NE(list.skipped[0].reason.find("not valid UTF-8"), std::string::npos) << list.skipped[0].reason;

  const auto split = write(dir / "split.txt", "gBR_sBM_cAll_d04_mBR0_ch01\ngBR_sBM_cAll_d04_mBR0_\xe9\n");
  const auto from_list = list_dances(from_split(split));
  EXPECT_EQ(from_list.dances.size(), 1u);
  ASSERT_EQ(from_list.skipped.size(), 1u);
  EXPECT_EQ(from_list.skipped[0].name, "gBR_sBM_cAll_d04_mBR0_\\xE9");
}

TEST(ListDances, TheValSplitResolvesEveryDanceAndSong) {
  const auto list = list_dances(from_split(test::shared_dir() / "data/aistpp/splits/val.txt", kMusic));
  ASSERT_EQ(list.dances.size(), 20u);
  EXPECT_TRUE(list.skipped.empty());
  EXPECT_EQ(list.dances[0].name, "gLH_sBM_cAll_d17_mLH4_ch01");
  EXPECT_EQ(list.dances[0].song, "mLH4");
  EXPECT_EQ(list.dances[0].song_file, kMusic / "mLH4.mp3");
  EXPECT_EQ(list.dances[19].split_index, 19);
}

TEST(ListDances, MissingFilesAndSongsAreSkippedWithTheirReason) {
  const auto dir = test::output_dir("inputs");
  const auto split = write(dir / "list.txt",
                           "# a comment\n"
                           "gBR_sBM_cAll_d04_mBR0_ch01\n\n"
                           "gBR_sBM_cAll_d99_mBR0_ch01\n"        // no such BVH
                           "gBR_sBM_cAll_d04_mBR0_ch01\r\n");    // listed twice (CRLF)
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "gBR_sBM_cAll_d04_mBR0_ch01.bvh");
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "gXX_sBM_cAll_d01_mXX9_ch01.bvh");
  const auto list = list_dances(from_split(split, kMusic));
  ASSERT_EQ(list.dances.size(), 1u);
  EXPECT_EQ(list.dances[0].split_index, 0);
  ASSERT_EQ(list.skipped.size(), 2u);
  EXPECT_NE(list.skipped[0].reason.find("no BVH file"), std::string::npos);
  EXPECT_EQ(list.skipped[1].reason, "listed more than once");

  const auto folder = list_dances(from_folder(dir, kMusic));
  ASSERT_EQ(folder.dances.size(), 1u);
  ASSERT_EQ(folder.skipped.size(), 1u);
  EXPECT_EQ(folder.skipped[0].name, "gXX_sBM_cAll_d01_mXX9_ch01");
  EXPECT_NE(folder.skipped[0].reason.find("song 'mXX9' missing"), std::string::npos);
}

TEST(ListDances, ASongMapNamesSongsOutsideAistppNaming) {
  const auto dir = test::output_dir("songmap");
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "salsa take 1.bvh");
  fs::copy_file(professional_bvh_dir() / "gBR_sBM_cAll_d04_mBR0_ch01.bvh", dir / "waltz.bvh");
  const auto map = write(dir / "songs.txt", "waltz mHO5.mp3\n");
  auto list = list_dances(from_folder(dir, kMusic, map));
  ASSERT_EQ(list.dances.size(), 1u);
  EXPECT_EQ(list.dances[0].name, "waltz");
  EXPECT_EQ(list.dances[0].song, "mHO5");
  ASSERT_EQ(list.skipped.size(), 1u);
  EXPECT_EQ(list.skipped[0].name, "salsa take 1");
}

TEST(ListDances, WithoutMusicSongsAreNotResolved) {
  const auto list = list_dances(from_split(test::shared_dir() / "data/aistpp/splits/test.txt"));
  ASSERT_EQ(list.dances.size(), 20u);
  EXPECT_TRUE(list.dances[0].song_file.empty());
}

TEST(ListDances, AnUnreadableListOrContradictorySourcesAreErrors) {
  EXPECT_THROW(list_dances(from_split("/nonexistent/list.txt")), Error);
  EXPECT_THROW(list_dances(InputSources{}), Error);
  const auto dir = test::output_dir("badmap");
  const auto map = write(dir / "songs.txt", "waltz\n");
  EXPECT_THROW(list_dances(from_folder(dir, {}, map)), Error);
}

}  // namespace
}  // namespace dancepro::augment
