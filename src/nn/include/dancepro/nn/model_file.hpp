// Model files: a module's parameters and buffers by name, in the safetensors layout
// (safetensors.hpp), with string metadata such as the resolved config. A file written by
// LibTorch 2.11 on the GPU loads in LibTorch 1.13 on the CPU (DESIGN §9 "model files").
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <torch/nn/module.h>

#include "dancepro/io/config.hpp"

namespace dancepro::nn {

// Metadata keys dancepro writes.
inline constexpr const char* kNetworkKey = "dancepro.network";  // "align" or "enhance"
inline constexpr const char* kConfigKey = "dancepro.config";    // the resolved config (YAML)
inline constexpr const char* kVersionKey = "dancepro.version";

// Writes every named parameter and buffer of `module` (as float32/… they are, copied to the
// CPU) with `metadata`, atomically.
void save_module(const torch::nn::Module& module, const std::filesystem::path& path,
                 const std::map<std::string, std::string>& metadata);

// Copies the file's tensors into `module`'s parameters and buffers of the same name, converting
// to each one's dtype and device. Throws dancepro::Error naming every tensor that is missing
// from the file, extra in it, or of another shape; `module` is left unchanged then.
// Returns the file's metadata.
std::map<std::string, std::string> load_module(torch::nn::Module& module,
                                               const std::filesystem::path& path);

// The metadata alone (the whole file is read and validated).
std::map<std::string, std::string> read_model_metadata(const std::filesystem::path& path);

}  // namespace dancepro::nn
