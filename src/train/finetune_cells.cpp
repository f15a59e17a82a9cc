#include "dancepro/train/finetune_cells.hpp"

#include <torch/torch.h>

#include "dancepro/nn/safetensors.hpp"

namespace dancepro::train {
namespace {

std::string names_of(const data::TrainingSet& set) {
  std::string names;
  for (const auto& a : set.dances.amateurs) names += a.name + '\n';
  return names;
}

}  // namespace

Cells cells_of(std::span<const BestMatches> matches) {
  Cells cells;
  for (const auto& m : matches) {
    align::Path c(m.size());
    for (std::size_t j = 0; j < m.size(); ++j) c[j] = {m[j], static_cast<std::int64_t>(j)};
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<BestMatches> matches_of(const Cells& cells) {
  std::vector<BestMatches> matches;
  for (const auto& c : cells) {
    BestMatches m(c.size());
    for (std::size_t j = 0; j < c.size(); ++j) m[j] = c[j].row;
    matches.push_back(std::move(m));
  }
  return matches;
}

void write_cells(const std::filesystem::path& path, const Cells& all, const data::TrainingSet& set,
                 const std::string& model, const std::string& method) {
  std::vector<std::int32_t> cells;
  std::vector<std::int64_t> lengths;
  for (const auto& p : all) {
    lengths.push_back(static_cast<std::int64_t>(p.size()));
    for (const auto& step : p) cells.insert(cells.end(), {static_cast<std::int32_t>(step.row), static_cast<std::int32_t>(step.col)});
  }
  nn::TensorFile file;
  file.tensors.emplace_back("cells", torch::tensor(cells, torch::kInt32).reshape({-1, 2}));
  file.tensors.emplace_back("lengths", torch::tensor(lengths, torch::kInt64));
  file.metadata = {{"alignment_model", model}, {"copies", names_of(set)}, {"method", method}};
  nn::write_tensor_file(path, file);
}

std::optional<Cells> read_cells(const std::filesystem::path& path, const data::TrainingSet& set, const std::string& method) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const nn::TensorFile file = nn::read_tensor_file(path);
  const auto copies = file.metadata.find("copies");
  if (copies == file.metadata.end() || copies->second != names_of(set)) return std::nullopt;
  const auto stored = file.metadata.find("method");
  if ((stored == file.metadata.end() ? std::string("dtw") : stored->second) != method) return std::nullopt;
  torch::Tensor cells, lengths;
  for (const auto& [name, t] : file.tensors) (name == "cells" ? cells : lengths) = t;
  Cells all;
  const auto* c = cells.data_ptr<std::int32_t>();
  for (std::int64_t i = 0, at = 0; i < lengths.numel(); ++i) {
    align::Path p(static_cast<std::size_t>(lengths[i].item<std::int64_t>()));
    for (auto& step : p) {
      step = {c[2 * at], c[2 * at + 1]};
      ++at;
    }
    all.push_back(std::move(p));
  }
  return all;
}

}  // namespace dancepro::train
