#include "dancepro/pipeline/models.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "dancepro/io/error.hpp"
#include "dancepro/io/hashing.hpp"
#include "dancepro/nn/model_file.hpp"

#ifndef DANCEPRO_MODEL_DIR
#error "DANCEPRO_MODEL_DIR must name data/models (src/pipeline/CMakeLists.txt)"
#endif

namespace dancepro::pipeline {
namespace {

// "1.2.3" → {1, 2, 3}; nullopt for anything else.
std::optional<std::array<long, 3>> parse_version(const std::string& text) {
  std::array<long, 3> v{};
  char tail = 0;
  if (std::sscanf(text.c_str(), "%ld.%ld.%ld%c", &v[0], &v[1], &v[2], &tail) != 3) return std::nullopt;
  if (v[0] < 0 || v[1] < 0 || v[2] < 0) return std::nullopt;
  return v;
}

ModelProvenance provenance_of(const std::filesystem::path& file, const char* network) {
  if (!std::filesystem::is_regular_file(file))
    throw Error(file.string(), std::string("no ") + network + " model here (a model folder holds align.safetensors "
                               "and enhance.safetensors; export-model makes them)");
  ModelProvenance p;
  p.file = file;
  p.network = network;
  const auto metadata = nn::read_model_metadata(file);
  const auto kind = metadata.find(nn::kNetworkKey);
  if (kind == metadata.end() || kind->second != network)
    throw Error(file.string(), std::string("not a dancepro ") + network + " network (it says '" +
                                   (kind == metadata.end() ? std::string() : kind->second) + "')");
  const auto version = metadata.find(nn::kVersionKey);
  p.version = version == metadata.end() ? "" : version->second;
  check_model_version(p.version, file);
  if (const auto note = metadata.find("dancepro.training_run"); note != metadata.end()) p.training_run = note->second;
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  p.bytes = bytes.size();
  char hash[32];
  std::snprintf(hash, sizeof hash, "fnv1a64:%016llx", static_cast<unsigned long long>(io::fnv1a64(bytes)));
  p.content_hash = hash;
  return p;
}

}  // namespace

std::filesystem::path default_model_dir() { return DANCEPRO_MODEL_DIR; }

void check_model_version(const std::string& version, const std::filesystem::path& file) {
  const auto have = parse_version(version);
  const auto ours = parse_version(DANCEPRO_VERSION);
  if (!have) throw Error(file.string(), "the model file names no dancepro version ('" + version + "')");
  if ((*have)[0] != (*ours)[0] || *have > *ours)
    throw Error(file.string(), "written by dancepro " + version + "; this build (" DANCEPRO_VERSION
                               ") reads models of version " + std::to_string((*ours)[0]) + ".x up to its own");
}

Models load_models(const std::filesystem::path& dir, bool alignment, bool enhancement, const c10::Device& device) {
  Models models;
  if (alignment) {
    models.align_file = provenance_of(dir / "align.safetensors", "align");
    models.align = nn::load_align_net(models.align_file.file, device);
    const auto metadata = nn::read_model_metadata(models.align_file.file);
    if (const auto preset = metadata.find("dancepro.music_preset"); preset != metadata.end())
      models.music_preset = preset->second;
  }
  if (enhancement) {
    models.enhance_file = provenance_of(dir / "enhance.safetensors", "enhance");
    models.enhance = nn::load_enhance_net(models.enhance_file.file, device);
  }
  return models;
}

}  // namespace dancepro::pipeline
