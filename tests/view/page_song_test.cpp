#include "dancepro/view/page_song.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dancepro/audio/encode.hpp"
#include "support/test_paths.hpp"

#include "dancepro/io/error.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

// Skips where the build has no decoder (the GPU machine's).
#define VIEW_REQUIRE_DECODER()                                                        \
  do {                                                                                \
    if (!audio::have_decoder()) GTEST_SKIP() << "this build has no audio decoder"; \
  } while (0)

TEST(PageSong, KnowsWhichFormatsBrowsersPlay) {
  EXPECT_EQ(browser_mime_type("a.mp3"), "audio/mpeg");
  EXPECT_EQ(browser_mime_type("dir/A.MP3"), "audio/mpeg");
  EXPECT_EQ(browser_mime_type("a.wav"), "audio/wav");
  EXPECT_EQ(browser_mime_type("a.opus"), "audio/ogg");
  EXPECT_EQ(browser_mime_type("a.flac"), "audio/flac");
  EXPECT_EQ(browser_mime_type("a.aiff"), "");
}

// The sample song, re-encoded as a compact Ogg/Opus file (32 kb/s, half the default target).
std::filesystem::path compact_song(const audio::Audio& decoded) {
  const auto path = dancepro::test::output_dir("compact") / "song.opus";
  const std::vector<std::uint8_t> bytes = audio::encode_ogg_opus(decoded, 32'000);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

TEST(PageSong, AutoEmbedsACompactOriginalWhenThePageHasRoom) {
  VIEW_REQUIRE_DECODER();
  audio::Audio decoded = audio::decode_audio(test::sample_song());
  decoded.samples.resize(static_cast<std::size_t>(8 * decoded.sample_rate));
  const std::filesystem::path compact = compact_song(decoded);
  const PageSong song = embed_song(compact, audio::decode_audio(compact), SongFormat::Auto, 64'000, 7.1, 10'000'000);
  EXPECT_EQ(song.mime, "audio/ogg");
  EXPECT_EQ(song.bytes.size(), std::filesystem::file_size(compact));
  EXPECT_EQ(song.name, "song.opus");
  EXPECT_EQ(song.encoding, "original opus");
  EXPECT_EQ(song.data_url().size(), song.data_url_size());
  EXPECT_EQ(song.data_url().rfind("data:audio/ogg;base64,", 0), 0u);
}

TEST(PageSong, AutoReencodesAHeavyOriginalThatWouldFit) {
  VIEW_REQUIRE_DECODER();
  // The AIST++ song is 320 kb/s: five times the 64 kb/s it would be re-encoded at.
  const audio::Audio decoded = audio::decode_audio(test::sample_song());
  const PageSong song = embed_song(test::sample_song(), decoded, SongFormat::Auto, 64'000, 7.1, 10'000'000);
  EXPECT_EQ(song.mime, "audio/ogg;codecs=opus");
}

TEST(PageSong, OriginalEmbedsTheFileAsItIs) {
  VIEW_REQUIRE_DECODER();
  const audio::Audio decoded = audio::decode_audio(test::sample_song());
  const PageSong song = embed_song(test::sample_song(), decoded, SongFormat::Original, 64'000, 7.1, 0);
  EXPECT_EQ(song.mime, "audio/mpeg");
  EXPECT_EQ(song.bytes.size(), std::filesystem::file_size(test::sample_song()));
  EXPECT_EQ(song.name, "mHO5.mp3");
  EXPECT_EQ(song.encoding, "original mp3");
  EXPECT_EQ(song.duration_s, decoded.duration_seconds());
  EXPECT_EQ(song.data_url().rfind("data:audio/mpeg;base64,", 0), 0u);
}

TEST(PageSong, AutoReencodesThePlayedPartWhenTheOriginalWouldBreakTheBudget) {
  VIEW_REQUIRE_DECODER();
  const audio::Audio decoded = audio::decode_audio(test::sample_song());
  // A room smaller than the original: re-encoding is the only way (even at a bitrate that would
  // make the original count as compact).
  const std::size_t original = std::filesystem::file_size(test::sample_song());
  const PageSong song = embed_song(test::sample_song(), decoded, SongFormat::Auto, 64'000, 7.1, original);
  EXPECT_EQ(song.mime, "audio/ogg;codecs=opus");
  // The page's 7.1 s and the one-second tail, at 44.1 kHz.
  EXPECT_NEAR(song.duration_s, 8.1, 1.0 / 44100);
  // 64 kb/s VBR: within a tenth of 8.1 s × 8 kB/s (encode_test checks the rate itself).
  EXPECT_NEAR(static_cast<double>(song.bytes.size()), 8.1 * 8000, 0.1 * 8.1 * 8000);
  EXPECT_EQ(song.encoding, "Ogg/Opus, 64 kb/s, mono, first 8.1 s");
}

TEST(PageSong, OpusKeepsAllOfASongShorterThanThePage) {
  VIEW_REQUIRE_DECODER();
  audio::Audio decoded = audio::decode_audio(test::sample_song());
  decoded.samples.resize(static_cast<std::size_t>(2 * decoded.sample_rate));
  const PageSong song = embed_song(test::sample_song(), decoded, SongFormat::Opus, 32'000, 60, 10'000'000);
  EXPECT_EQ(song.duration_s, 2.0);
  EXPECT_EQ(song.encoding, "Ogg/Opus, 32 kb/s, mono, 2.0 s");
}

TEST(PageSong, OriginalRefusesAFormatBrowsersDoNotPlay) {
  audio::Audio decoded;
  decoded.sample_rate = 44100;
  decoded.samples.assign(44100, 0.0f);
  try {
    embed_song("song.aiff", decoded, SongFormat::Original, 64'000, 1, 10'000'000);
    FAIL() << "an AIFF file was embedded as it is";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "song.aiff");
    EXPECT_EQ(e.message(), "browsers do not play .aiff files; embed it re-encoded (--song-format opus)");
  }
}

}  // namespace
}  // namespace dancepro::view
