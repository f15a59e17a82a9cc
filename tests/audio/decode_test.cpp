#include "dancepro/audio/decode.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"
#include "wav_files.hpp"

namespace dancepro::audio {
namespace {

std::string sha256_of_float32_samples(const std::vector<float>& samples) {
  const auto path = dancepro::test::output_dir("sha") / "samples.f32";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(samples.data()),
             static_cast<std::streamsize>(samples.size() * sizeof(float)));
  std::string out;
  EXPECT_EQ(dancepro::test::run_command("sha256sum " + path.string(), &out), 0) << out;
  return out.substr(0, 64);
}

// The error a decode of `path` throws, checked to be about that file.
std::string decode_error(const std::filesystem::path& path) {
  try {
    decode_audio(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.message();
  }
  ADD_FAILURE() << "decoding " << path << " did not fail";
  return {};
}

class DecodeGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(DecodeGolden, MatchesTheReferenceDecoderSampleForSample) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const Audio full = decode_audio(c.input_file);
  EXPECT_EQ(full.sample_rate, 44100);
  if (c.json["input"].contains("full_length_samples")) {
    EXPECT_EQ(static_cast<std::int64_t>(full.samples.size()), c.json["input"]["full_length_samples"]);
  }

  const Audio audio = test::golden_input(c);
  const auto& stats = c.json["audio"];
  ASSERT_EQ(static_cast<std::int64_t>(audio.samples.size()), stats["n_samples"]);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(audio.samples[i], stats["first8"][i].get<float>()) << "sample " << i;
  double sum = 0, sum_squares = 0;
  float max_abs = 0;
  for (const float s : audio.samples) {
    sum += s;
    sum_squares += static_cast<double>(s) * s;
    max_abs = std::max(max_abs, std::abs(s));
  }
  // Tolerances: the samples are the golden's bit for bit (the SHA-256 below: libsndfile's MPEG
  // decoder, mpg123, uses its AVX synthesis on every AVX CPU), so only the order of the float64
  // sums may differ from numpy's pairwise one: γ_n of Σ|s| ≤ n · max|s| and of Σs².
  const double n = static_cast<double>(audio.samples.size());
  EXPECT_NEAR(sum, stats["sum_f64"].get<double>(),
              dancepro::test::reordering_bound(n * stats["max_abs"].get<double>(), {n}, dancepro::test::kFloat64Roundoff));
  EXPECT_NEAR(sum_squares, stats["sumsq_f64"].get<double>(), dancepro::test::reordering_bound(sum_squares, {n}, dancepro::test::kFloat64Roundoff));
  EXPECT_EQ(max_abs, stats["max_abs"].get<float>());
  EXPECT_EQ(sha256_of_float32_samples(audio.samples), stats["sha256_f32le"].get<std::string>());

  if (c.json["input"].contains("snippet_file")) {
    const std::vector<float> snippet = test::read_golden_vector(c.json["input"]["snippet_file"]);
    const std::int64_t from = c.json["input"]["snippet_samples"][0];
    for (std::size_t i = 0; i < snippet.size(); ++i)
      ASSERT_EQ(full.samples[from + i], snippet[i]) << "snippet sample " << i;
  }
}

std::vector<std::string> all_case_names() {
  std::vector<std::string> names = test::preset_case_names();
  names.push_back("mBR0_alt");
  return names;
}

INSTANTIATE_TEST_SUITE_P(Golden, DecodeGolden, ::testing::ValuesIn(all_case_names()), test::CaseName());

TEST(DecodeAudio, ReadsPcm16AsInt16Over32768) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("pcm") / "ramp.wav";
  std::vector<float> samples(4096);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = std::sin(0.01f * static_cast<float>(i));
  test::write_wav(path, {.channels = 1, .sample_rate = 22050}, samples);
  const Audio audio = decode_audio(path);
  EXPECT_EQ(audio.sample_rate, 22050);
  ASSERT_EQ(audio.samples.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto pcm = static_cast<std::int16_t>(std::lround(samples[i] * 32767.0f));
    ASSERT_EQ(audio.samples[i], static_cast<float>(pcm) / 32768.0f) << "sample " << i;
  }
}

TEST(DecodeAudio, MixesStereoFilesToTheChannelMean) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("stereo") / "stereo.wav";
  std::vector<float> interleaved;
  for (int i = 0; i < 3000; ++i) {
    interleaved.push_back(0.25f);
    interleaved.push_back(i % 2 ? 0.5f : -0.5f);
  }
  test::write_wav(path, {.channels = 2, .sample_rate = 44100, .float32 = true}, interleaved);
  const Audio audio = decode_audio(path);
  ASSERT_EQ(audio.samples.size(), 3000u);
  EXPECT_EQ(audio.samples[0], (0.25f - 0.5f) / 2.0f);
  EXPECT_EQ(audio.samples[1], (0.25f + 0.5f) / 2.0f);
}

TEST(MixToMono, SumsChannelsInOrderThenDividesInFloat32) {
  // 1e8 + 1 rounds away in float32 before the third channel is added.
  const std::vector<float> frames = {1e8f, 1.0f, -1e8f, 3.0f, 3.0f, 3.0f};
  const std::vector<float> mono = mix_to_mono(frames, 3);
  ASSERT_EQ(mono.size(), 2u);
  EXPECT_EQ(mono[0], ((0.0f + 1e8f) + 1.0f + -1e8f) / 3.0f);
  EXPECT_EQ(mono[0], 0.0f);
  EXPECT_EQ(mono[1], 3.0f);
}

TEST(MixToMono, RejectsSamplesThatAreNotWholeFrames) {
  const std::vector<float> samples = {1, 2, 3};
  EXPECT_THROW(mix_to_mono(samples, 2), Error);
  EXPECT_THROW(mix_to_mono(samples, 0), Error);
}

TEST(DecodeAudio, SaysWhetherThisBuildCanDecode) {
#ifdef DANCEPRO_WITH_SNDFILE
  EXPECT_TRUE(have_decoder());
#else
  EXPECT_FALSE(have_decoder());
  const auto path = test::golden_dir() / "synth_click120.wav";
  EXPECT_NE(decode_error(path).find("no audio decoder"), std::string::npos);
#endif
}

TEST(DecodeAudio, RejectsAMissingFile) {
  DANCEPRO_REQUIRE_DECODER();
  EXPECT_EQ(decode_error(dancepro::test::output_dir("missing") / "nothing.mp3"), "no such file");
}

TEST(DecodeAudio, RejectsADirectory) {
  DANCEPRO_REQUIRE_DECODER();
  EXPECT_NE(decode_error(dancepro::test::output_dir("dir")).find("directory"), std::string::npos);
}

TEST(DecodeAudio, RejectsAFileItMayNotRead) {
  DANCEPRO_REQUIRE_DECODER();
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  const auto path = dancepro::test::output_dir("unreadable") / "locked.wav";
  test::write_wav(path, {}, std::vector<float>(4096, 0.1f));
  std::filesystem::permissions(path, std::filesystem::perms::none);
  EXPECT_NE(decode_error(path).find("cannot decode"), std::string::npos);
}

TEST(DecodeAudio, RejectsACorruptFile) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("corrupt") / "broken.wav";
  std::ofstream(path, std::ios::binary) << "RIFF\x24\x10\0\0WAVEfmt \x10\0\0\0garbage that is no format chunk";
  EXPECT_NE(decode_error(path).find("cannot decode"), std::string::npos);
}

TEST(DecodeAudio, RejectsAFileThatIsNoAudio) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("text") / "notes.mp3";
  std::ofstream(path) << "these are the lyrics, not the song\n";
  EXPECT_NE(decode_error(path).find("cannot decode"), std::string::npos);
}

TEST(DecodeAudio, RejectsAFileWithNoChannels) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("channels") / "none.wav";
  test::write_wav(path, {.channels = 0}, std::vector<float>(4096, 0.1f));
  EXPECT_FALSE(decode_error(path).empty());
}

TEST(DecodeAudio, RejectsAFileWithNoSampleRate) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("rate") / "zero.wav";
  test::write_wav(path, {.sample_rate = 0}, std::vector<float>(4096, 0.1f));
  EXPECT_FALSE(decode_error(path).empty());
}

TEST(DecodeAudio, RejectsAFileWithNoSamples) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("empty") / "empty.wav";
  test::write_wav(path, {}, std::vector<float>{});
  EXPECT_NE(decode_error(path).find("no samples"), std::string::npos);
}

TEST(DecodeAudio, RejectsNonFiniteSamples) {
  DANCEPRO_REQUIRE_DECODER();
  const auto path = dancepro::test::output_dir("nan") / "nan.wav";
  std::vector<float> samples(4096, 0.1f);
  samples[1234] = std::numeric_limits<float>::quiet_NaN();
  test::write_wav(path, {.float32 = true}, samples);
  EXPECT_EQ(decode_error(path), "non-finite sample at frame 1234, channel 0");
}

}  // namespace
}  // namespace dancepro::audio
