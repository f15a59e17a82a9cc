// Small WAV files written byte by byte, so that tests can make exactly the broken headers and
// samples the decoder must reject (no channels, no rate, NaN samples, …).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

namespace dancepro::audio::test {

struct WavHeader {
  int channels = 1;
  int sample_rate = 44100;
  bool float32 = false;  // IEEE float (format 3) instead of 16-bit PCM (format 1)
};

// Writes a canonical 44-byte-header WAV; `samples` are interleaved, in [-1, 1] for PCM (rounded
// to int16 · 32767) and written as they are for float.
void write_wav(const std::filesystem::path& path, const WavHeader& header,
               std::span<const float> samples);

}  // namespace dancepro::audio::test
