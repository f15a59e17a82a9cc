// The model file a run ships (data/models/): its network file (nn/network_file.hpp) with the
// floating-point tensors optionally narrowed to float16 — half the bytes; nn::load_module widens
// them back into the float32 network — its metadata kept, and the run's resolved training config
// and provenance added (`dancepro.training_config`, `dancepro.training_run`), so that a shipped
// model says how it was made.
#pragma once

#include <filesystem>
#include <string>

namespace dancepro::train {

struct ModelExport {
  std::filesystem::path run;  // a run directory (run_directory.hpp): its model.safetensors and config.yaml
  std::filesystem::path out;  // the file to write (atomically)
  bool float16 = true;
  std::string note;           // free text, e.g. the schedule and the validation metrics
};

// Throws dancepro::Error if the run has no model file or config.
void export_model(const ModelExport& request);

}  // namespace dancepro::train
