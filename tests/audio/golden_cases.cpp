#include "golden_cases.hpp"

#include <fstream>
#include <stdexcept>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/npy.hpp"
#include "support/test_paths.hpp"

namespace dancepro::audio::test {

std::filesystem::path golden_dir() { return dancepro::test::shared_dir() / "golden" / "audio"; }

const nlohmann::json& golden_json() {
  static const nlohmann::json json = [] {
    std::ifstream in(golden_dir() / "golden.json");
    if (!in) throw std::runtime_error("cannot open " + (golden_dir() / "golden.json").string());
    return nlohmann::json::parse(in);
  }();
  return json;
}

std::vector<std::string> preset_case_names() {
  std::vector<std::string> names;
  for (const auto& c : golden_json()["cases"])
    if (c.contains("exact") && c.contains("official")) names.push_back(c["name"]);
  return names;
}

GoldenCase golden_case(const std::string& name) {
  for (const auto& c : golden_json()["cases"]) {
    if (c["name"] != name) continue;
    GoldenCase out;
    out.name = name;
    out.json = c;
    const auto& input = c["input"];
    const std::string file = input["file"];
    out.input_file = input["kind"] == "synthetic" ? golden_dir() / file
                                                  : dancepro::test::shared_dir() / file;
    out.begin = input["samples"][0];
    out.end = input["samples"][1];
    return out;
  }
  throw std::runtime_error("no golden case " + name);
}

Audio golden_input(const GoldenCase& c) {
  Audio audio = decode_audio(c.input_file);
  if (static_cast<std::int64_t>(audio.samples.size()) < c.end)
    throw std::runtime_error(c.name + ": decoded fewer samples than the case uses");
  audio.samples = std::vector<float>(audio.samples.begin() + c.begin, audio.samples.begin() + c.end);
  return audio;
}

Spectrogram golden_input_db(const GoldenCase& c, const FeaturePreset& preset) {
  return preset_db(preset_mel(golden_input(c), preset), preset);
}

Spectrogram read_golden_matrix(const std::string& file) {
  const io::NpyArray array = io::read_npy(golden_dir() / file);
  if (array.shape.size() != 2) throw std::runtime_error(file + " is not 2-D");
  const std::vector<float> values = array.to<float>();
  const std::int64_t rows = array.shape[0], cols = array.shape[1];
  Spectrogram out(rows, cols);
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t t = 0; t < cols; ++t) out(r, t) = values[r * cols + t];
  return out;
}

std::vector<float> read_golden_vector(const std::string& file) {
  return io::read_npy(golden_dir() / file).to<float>();
}

std::vector<std::int64_t> read_golden_frames(const std::string& file) {
  return io::read_npy(golden_dir() / file).to<std::int64_t>();
}

FrameRanges frame_ranges(const nlohmann::json& array_entry) {
  FrameRanges ranges;
  for (const auto& r : array_entry["frames"]) ranges.emplace_back(r[0], r[1]);
  return ranges;
}

Spectrogram select_frames(const Spectrogram& full, const FrameRanges& ranges) {
  Eigen::Index count = 0;
  for (const auto& [a, b] : ranges) count += b - a;
  Spectrogram out(full.rows(), count);
  Eigen::Index at = 0;
  for (const auto& [a, b] : ranges) {
    out.middleCols(at, b - a) = full.middleCols(a, b - a);
    at += b - a;
  }
  return out;
}

}  // namespace dancepro::audio::test
