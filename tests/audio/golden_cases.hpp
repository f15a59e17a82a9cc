// The audio golden cases of ../shared/golden/audio/golden.json (librosa 0.10.2), for the parity
// tests: each case's input signal, its reference arrays, and which frames the arrays keep.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio::test {

// Frame ranges [a, b) whose columns an array keeps, concatenated.
using FrameRanges = std::vector<std::pair<std::int64_t, std::int64_t>>;

struct GoldenCase {
  std::string name;
  nlohmann::json json;                 // the case's entry
  std::filesystem::path input_file;    // the WAV or MP3
  std::int64_t begin = 0, end = 0;     // the samples of the decoded file the case uses
};

std::filesystem::path golden_dir();
const nlohmann::json& golden_json();

// The cases with `exact` and `official` results: the two synthetic WAVs and the ten songs
// (mBR0_alt, the option variants, is read by name).
std::vector<std::string> preset_case_names();
GoldenCase golden_case(const std::string& name);

// The decoded file cut to [begin, end), as the generator used it.
Audio golden_input(const GoldenCase& c);
// That input's whole-song dB under `preset` (mel, then the preset's dB scale).
Spectrogram golden_input_db(const GoldenCase& c, const FeaturePreset& preset);

// A stored (80, F) float32 array as an 80 × F Spectrogram, and a 1-D array as a vector.
Spectrogram read_golden_matrix(const std::string& file);
std::vector<float> read_golden_vector(const std::string& file);
std::vector<std::int64_t> read_golden_frames(const std::string& file);

FrameRanges frame_ranges(const nlohmann::json& array_entry);
// The columns of `full` in `ranges`, concatenated (how the golden arrays are stored).
Spectrogram select_frames(const Spectrogram& full, const FrameRanges& ranges);

// Names value-parameterised tests after their case (MelSpectrogram.MatchesLibrosa/mBR0).
struct CaseName {
  std::string operator()(const ::testing::TestParamInfo<std::string>& info) const {
    return info.param;
  }
};

}  // namespace dancepro::audio::test

// Skips a test that decodes files in a build without libsndfile (the GPU machine's).
#define DANCEPRO_REQUIRE_DECODER()                                                   \
  do {                                                                               \
    if (!::dancepro::audio::have_decoder())                                          \
      GTEST_SKIP() << "this build has no audio decoder (DANCEPRO_WITH_SNDFILE=OFF)"; \
  } while (0)
