#include "dancepro/train/model_export.hpp"

#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "dancepro/train/run_directory.hpp"

namespace dancepro::train {

void export_model(const ModelExport& request) {
  const RunDirectory run = open_run_directory(request.run);
  if (!std::filesystem::exists(run.model())) throw Error(run.model().string(), "the run has no model file yet");
  nn::TensorFile file = nn::read_tensor_file(run.model());
  if (request.float16)
    for (auto& [name, tensor] : file.tensors)
      if (tensor.is_floating_point()) tensor = tensor.to(torch::kFloat16);
  file.metadata["dancepro.training_config"] = read_run_config(run);
  file.metadata["dancepro.training_run"] = request.note;
  if (request.out.has_parent_path()) std::filesystem::create_directories(request.out.parent_path());
  nn::write_tensor_file(request.out, file);
}

}  // namespace dancepro::train
