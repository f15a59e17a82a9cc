// WAV files read without libsndfile: what a build without it (the GPU machine, DESIGN §8) decodes,
// so that `enhance` runs there on a song saved as WAV. RIFF/WAVE with PCM of 8 (unsigned), 16, 24
// or 32 bits, or IEEE float of 32 or 64 bits, plain or WAVE_FORMAT_EXTENSIBLE, any channel count.
// Samples are scaled as libsndfile scales them to float (an n-bit integer over 2^(n−1); 8-bit:
// (v − 128)/128) and mixed to mono by mix_to_mono, so the result equals decode_audio's.
#pragma once

#include <filesystem>

#include "dancepro/audio/decode.hpp"

namespace dancepro::audio {

// Throws dancepro::Error("PATH: …") for a file that is not such a WAV, a truncated or inconsistent
// header, no channels, no rate, no samples, or a non-finite float sample.
Audio read_wav(const std::filesystem::path& path);

}  // namespace dancepro::audio
