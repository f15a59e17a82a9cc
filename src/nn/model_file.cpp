#include "dancepro/nn/model_file.hpp"

#include <torch/torch.h>

#include <set>
#include <vector>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/safetensors.hpp"

namespace dancepro::nn {
namespace {

// Parameters and buffers by name, as torch's state dict has them.
std::vector<std::pair<std::string, torch::Tensor>> state_of(const torch::nn::Module& module) {
  std::vector<std::pair<std::string, torch::Tensor>> state;
  for (const auto& item : module.named_parameters(/*recurse=*/true)) state.emplace_back(item.key(), item.value());
  for (const auto& item : module.named_buffers(/*recurse=*/true)) state.emplace_back(item.key(), item.value());
  return state;
}

}  // namespace

void save_module(const torch::nn::Module& module, const std::filesystem::path& path,
                 const std::map<std::string, std::string>& metadata) {
  write_tensor_file(path, TensorFile{state_of(module), metadata});
}

std::map<std::string, std::string> load_module(torch::nn::Module& module,
                                               const std::filesystem::path& path) {
  TensorFile file = read_tensor_file(path);
  std::map<std::string, torch::Tensor> stored(file.tensors.begin(), file.tensors.end());
  const auto state = state_of(module);

  std::vector<std::string> problems;
  std::set<std::string> expected;
  for (const auto& [name, target] : state) {
    expected.insert(name);
    const auto found = stored.find(name);
    if (found == stored.end())
      problems.push_back("missing tensor '" + name + "' " + c10::str(target.sizes()));
    else if (found->second.sizes() != target.sizes())
      problems.push_back("tensor '" + name + "' is " + c10::str(found->second.sizes()) +
                         ", the network expects " + c10::str(target.sizes()));
  }
  for (const auto& [name, tensor] : stored)
    if (!expected.count(name)) problems.push_back("unexpected tensor '" + name + "'");
  if (!problems.empty()) {
    std::string message = "does not fit this network:";
    for (const auto& p : problems) message += "\n  " + p;
    throw Error(path.string(), message);
  }

  torch::NoGradGuard no_grad;
  for (const auto& [name, target] : state) target.copy_(stored.at(name));
  return file.metadata;
}

std::map<std::string, std::string> read_model_metadata(const std::filesystem::path& path) {
  return read_tensor_file(path).metadata;
}

}  // namespace dancepro::nn
