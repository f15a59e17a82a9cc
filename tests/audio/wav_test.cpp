// The WAV reader of builds without libsndfile gives what libsndfile gives.
#include "dancepro/audio/wav.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"
#include "wav_files.hpp"

namespace dancepro::audio {
namespace {

std::vector<float> ramp(std::size_t n) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(0.01f * static_cast<float>(i)) * 0.9f;
  return v;
}

TEST(ReadWav, GivesTheSamplesLibsndfileGives) {
  if (!have_decoder()) GTEST_SKIP() << "this build has no libsndfile to compare with";
  const auto dir = dancepro::test::output_dir("wav");
  for (const bool float32 : {false, true}) {
    for (const int channels : {1, 2, 3}) {
      const auto file = dir / ("c" + std::to_string(channels) + (float32 ? "f" : "i") + ".wav");
      test::write_wav(file, {channels, 22050, float32}, ramp(300 * static_cast<std::size_t>(channels)));
      const Audio ours = read_wav(file);
      const Audio theirs = decode_audio(file);
      EXPECT_EQ(ours.sample_rate, theirs.sample_rate);
      EXPECT_EQ(ours.samples, theirs.samples) << file;  // the same integer scaling and float32 mean
    }
  }
}

TEST(ReadWav, RefusesWhatIsNotAWavItReads) {
  const auto dir = dancepro::test::output_dir("bad");
  std::ofstream(dir / "text.wav") << "not a riff file at all";
  EXPECT_THROW(read_wav(dir / "text.wav"), Error);
  test::write_wav(dir / "empty.wav", {1, 44100, false}, std::vector<float>{});
  EXPECT_THROW(read_wav(dir / "empty.wav"), Error);
  test::write_wav(dir / "norate.wav", {1, 0, false}, ramp(10));
  EXPECT_THROW(read_wav(dir / "norate.wav"), Error);
  const std::vector<float> nan = {0.f, std::nanf(""), 0.f};
  test::write_wav(dir / "nan.wav", {1, 44100, true}, nan);
  EXPECT_THROW(read_wav(dir / "nan.wav"), Error);
}

}  // namespace
}  // namespace dancepro::audio
