#include "dancepro/audio/encode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "dancepro/audio/resample.hpp"
#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"
#include "support/test_paths.hpp"

namespace dancepro::audio {
namespace {

Audio two_tones(double seconds, double rate) {
  Audio audio;
  audio.sample_rate = rate;
  audio.samples.resize(static_cast<std::size_t>(seconds * rate));
  for (std::size_t i = 0; i < audio.samples.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    audio.samples[i] = static_cast<float>(0.4 * std::sin(2 * std::numbers::pi * 440 * t) +
                                          0.2 * std::sin(2 * std::numbers::pi * 1000 * t));
  }
  return audio;
}

// Encodes, writes the bytes to a file and decodes them again (decode.hpp reads Ogg/Opus).
Audio round_trip(const Audio& audio, int bitrate, std::size_t* bytes = nullptr) {
  const std::vector<std::uint8_t> encoded = encode_ogg_opus(audio, bitrate);
  if (bytes) *bytes = encoded.size();
  const auto path = dancepro::test::output_dir("opus") / "song.opus";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(encoded.data()), static_cast<std::streamsize>(encoded.size()));
  return decode_audio(path);
}

TEST(EncodeOggOpus, DecodesBackAt48kHzWithTheSameLength) {
  DANCEPRO_REQUIRE_DECODER();
  const Audio tones = two_tones(3.0, 44100);
  const Audio back = round_trip(tones, 64'000);
  EXPECT_EQ(back.sample_rate, 48000);
  // Ogg/Opus stores the exact length (the pre-skip and the end trimming are in the granule
  // positions), so the decoder gives back every sample of the 48 kHz signal and no padding.
  EXPECT_EQ(back.samples.size(), resample(tones.samples, 44100, 48000).size());
}

TEST(EncodeOggOpus, KeepsTheWaveformInPlace) {
  DANCEPRO_REQUIRE_DECODER();
  const Audio tones = two_tones(3.0, 44100);
  const Audio back = round_trip(tones, 64'000);
  const std::vector<float> reference = resample(tones.samples, 44100, 48000);
  // The middle second, away from the encoder's start-up: a decoded stream that was not trimmed
  // by its pre-skip (312 samples at least) would be shifted and decorrelate these tones.
  double dot = 0, a2 = 0, b2 = 0;
  for (std::size_t i = 48000; i < 96000; ++i) {
    dot += static_cast<double>(reference[i]) * back.samples[i];
    a2 += static_cast<double>(reference[i]) * reference[i];
    b2 += static_cast<double>(back.samples[i]) * back.samples[i];
  }
  EXPECT_GT(dot / std::sqrt(a2 * b2), 0.99);
}

TEST(EncodeOggOpus, MusicComesOutNearTheTargetBitrate) {
  DANCEPRO_REQUIRE_DECODER();
  const Audio song = decode_audio(dancepro::test::source_dir() / "data/samples/mHO5.mp3");
  Audio part = song;
  part.samples.resize(static_cast<std::size_t>(10 * song.sample_rate));
  for (const int bitrate : {32'000, 64'000, 96'000}) {
    const std::size_t bytes = encode_ogg_opus(part, bitrate).size();
    const double rate = 8.0 * static_cast<double>(bytes) / part.duration_seconds();
    // A VBR target: Opus spends more on dense passages and less on quiet ones; over ten seconds
    // of music it lands within a tenth of the target (Ogg's page overhead is under 1 %).
    EXPECT_NEAR(rate, bitrate, 0.1 * bitrate) << bitrate;
  }
}

TEST(EncodeOggOpus, RejectsAnEmptySignalAndBitratesOutsideOpusRange) {
  EXPECT_THROW(encode_ogg_opus(Audio{}, 64'000), Error);
  const Audio tones = two_tones(0.1, 48000);
  EXPECT_THROW(encode_ogg_opus(tones, kOpusMinBitrate - 1), Error);
  EXPECT_THROW(encode_ogg_opus(tones, kOpusMaxBitrate + 1), Error);
}

}  // namespace
}  // namespace dancepro::audio
