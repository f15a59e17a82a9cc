// The networks `enhance` runs: a folder with align.safetensors (the alignment network) and
// enhance.safetensors (the enhancement network) — data/models/ by default, the shipped ones —
// checked for their kind and version, with what is known of where they came from.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <c10/core/Device.h>

#include "dancepro/nn/network_file.hpp"

namespace dancepro::pipeline {

// What a report says about one model file.
struct ModelProvenance {
  std::filesystem::path file;
  std::string network;       // "align" or "enhance"
  std::string version;       // dancepro version that wrote it
  std::string training_run;  // the note export-model stored ("" when none)
  std::uintmax_t bytes = 0;
  std::string content_hash;  // "fnv1a64:…" of the file's bytes
};

struct Models {
  std::optional<nn::LoadedAlignNet> align;
  ModelProvenance align_file;
  std::optional<nn::LoadedEnhanceNet> enhance;
  ModelProvenance enhance_file;
  // The music preset the alignment network was trained on: the file's `dancepro.music_preset`,
  // else "exact" (every model dancepro has trained so far).
  std::string music_preset = "exact";
};

// data/models/ of the source tree this library was built from.
std::filesystem::path default_model_dir();

// Loads `dir`/align.safetensors when `alignment` and `dir`/enhance.safetensors when
// `enhancement`, on `device`, in eval mode. Throws dancepro::Error naming the file when it is
// missing, not a dancepro model of that network, or written by a newer dancepro than this one.
Models load_models(const std::filesystem::path& dir, bool alignment, bool enhancement, const c10::Device& device);

// Throws dancepro::Error naming `file` unless `version` ("MAJOR.MINOR.PATCH") is one this build
// reads: the same major version and not newer than this build.
void check_model_version(const std::string& version, const std::filesystem::path& file);

}  // namespace dancepro::pipeline
