#include "dancepro/train/alignment_paths.hpp"

#include <torch/torch.h>

#include "dancepro/align/best_match.hpp"
#include "dancepro/align/dtw.hpp"
#include "dancepro/data/batch.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/progress.hpp"
#include "dancepro/nn/affinity.hpp"
#include "dancepro/train/autocast.hpp"
#ifdef DANCEPRO_WITH_CUDA
#include "dancepro/align/dtw_cuda.hpp"
#endif

namespace dancepro::train {
namespace {

// DESIGN §5.4: the stride-1 encoders need T̄ ≥ T + 48 for padding-independent outputs (the
// network's own reach, for other kernels), rounded up to 8 frames.
int padded_length(const nn::AlignNet& net, int frames) { return (net->padding_independent_length(frames) + 7) / 8 * 8; }

// The min–max normalised affinity of copy `e` alone, [T̄, T̄] on `device` (its L × L block is
// what DTW and the best matches take).
torch::Tensor normalised_affinity(nn::AlignNet& net, const data::TrainingSet& set, int e,
                                  const c10::Device& device, bool bf16) {
  const int frames = set.frames(e);
  const int examples[] = {e};
  const data::CropWindow windows[] = {{0, frames}};
  const data::Batch batch = data::make_batch(set, examples, windows, data::align_request(padded_length(net, frames)));
  torch::Tensor affinity;
  {
    AutocastScope autocast(device, bf16);
    const nn::AlignLatents latents = net->forward(batch.motion_features.to(device), batch.music.to(device), batch.padding.to(device));
    affinity = nn::affinity(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32));
  }
  return nn::minmax_normalise(affinity)[0];
}

torch::Tensor host_block(const torch::Tensor& normalised, int frames) {
  return normalised.narrow(0, 0, frames).narrow(1, 0, frames).to(torch::kFloat32).cpu().contiguous();
}

align::Path cpu_path(const torch::Tensor& normalised, int frames) {
  const torch::Tensor block = host_block(normalised, frames);
  const Eigen::Map<const align::CostMatrix<float>> cost(block.data_ptr<float>(), frames, frames);
  return align::dtw(cost).path;
}

#ifdef DANCEPRO_WITH_CUDA
align::Path cuda_path(const torch::Tensor& normalised, int frames) {
  const torch::Tensor cost = normalised.to(torch::kFloat32).contiguous().unsqueeze(0);
  align::DtwCudaBatch batch;
  batch.costs = cost.data_ptr<float>();
  batch.cost_type = align::CudaCostType::Float32;
  batch.batch = 1;
  batch.rows = batch.cols = cost.size(1);
  batch.block_rows = {frames};
  batch.block_cols = {frames};
  const auto ints = torch::TensorOptions(torch::kInt32).device(cost.device());
  torch::Tensor totals = torch::empty({1}, torch::TensorOptions(torch::kFloat64).device(cost.device()));
  torch::Tensor cells = torch::empty({1, batch.rows + batch.cols - 1, 2}, ints);
  torch::Tensor lengths = torch::empty({1}, ints);
  torch::Tensor workspace = torch::empty({static_cast<std::int64_t>(align::dtw_cuda_workspace_bytes(batch))},
                                         torch::TensorOptions(torch::kUInt8).device(cost.device()));
  align::dtw_cuda(batch, {totals.data_ptr<double>(), cells.data_ptr<std::int32_t>(), lengths.data_ptr<std::int32_t>(), nullptr},
                  workspace.data_ptr(), static_cast<std::size_t>(workspace.numel()));
  const int n = lengths.cpu().item<std::int32_t>();
  if (n == 0) throw Error("DTW on the GPU found a non-finite affinity");
  const torch::Tensor host = cells.cpu();
  const auto* p = host.data_ptr<std::int32_t>();
  align::Path path(n);
  for (int k = 0; k < n; ++k) path[k] = {p[2 * k], p[2 * k + 1]};
  return path;
}
#endif

// Calls `use(e, normalised)` with each copy's normalised affinity, `net` in eval mode without
// gradients (its mode restored after), under a progress bar.
template <class Use>
void for_each_affinity(nn::AlignNet& net, const data::TrainingSet& set, const c10::Device& device, bool bf16,
                       const std::string& label, Use&& use) {
  const bool was_training = net->is_training();
  net->eval();
  torch::NoGradGuard no_grad;
  io::Progress bar(label, set.size(), "dances");
  for (int e = 0; e < set.size(); ++e) {
    use(e, normalised_affinity(net, set, e, device, bf16));
    bar.advance();
  }
  bar.finish();
  if (was_training) net->train();
}

}  // namespace

DtwPlace parse_dtw_place(const std::string& name, const c10::Device& device) {
#ifdef DANCEPRO_WITH_CUDA
  const bool have_kernel = true;
#else
  const bool have_kernel = false;
#endif
  if (name == "cpu") return DtwPlace::Cpu;
  if (name == "auto") return have_kernel && device.is_cuda() ? DtwPlace::Cuda : DtwPlace::Cpu;
  if (name == "cuda") {
    if (!have_kernel) throw Error("finetune.dtw: cuda needs a build with DANCEPRO_WITH_CUDA");
    if (!device.is_cuda()) throw Error("finetune.dtw: cuda needs training.device cuda");
    return DtwPlace::Cuda;
  }
  throw Error("finetune.dtw: expected auto, cpu or cuda, got '" + name + "'");
}

std::vector<align::Path> predict_paths(nn::AlignNet& net, const data::TrainingSet& set,
                                       const c10::Device& device, bool bf16, DtwPlace dtw,
                                       const std::string& label) {
  std::vector<align::Path> paths;
  paths.reserve(set.size());
  for_each_affinity(net, set, device, bf16, label, [&](int e, const torch::Tensor& normalised) {
#ifdef DANCEPRO_WITH_CUDA
    paths.push_back(dtw == DtwPlace::Cuda ? cuda_path(normalised, set.frames(e)) : cpu_path(normalised, set.frames(e)));
#else
    (void)dtw;
    paths.push_back(cpu_path(normalised, set.frames(e)));
#endif
  });
  return paths;
}

std::vector<BestMatches> predict_best_matches(nn::AlignNet& net, const data::TrainingSet& set,
                                              const c10::Device& device, bool bf16, const std::string& label) {
  std::vector<BestMatches> matches;
  matches.reserve(set.size());
  for_each_affinity(net, set, device, bf16, label, [&](int e, const torch::Tensor& normalised) {
    const int frames = set.frames(e);
    const torch::Tensor block = host_block(normalised, frames);
    const Eigen::Map<const align::CostMatrix<float>> cost(block.data_ptr<float>(), frames, frames);
    matches.push_back(align::best_row_per_column(cost));
  });
  return matches;
}

std::vector<data::SparseAlignment> best_match_alignments(std::span<const BestMatches> matches,
                                                         const data::TrainingSet& set) {
  if (matches.size() != static_cast<std::size_t>(set.size())) throw Error("one set of best matches per copy of the set");
  std::vector<data::SparseAlignment> out;
  out.reserve(matches.size());
  for (int e = 0; e < set.size(); ++e) out.push_back(data::best_match_alignment(matches[e], set.frames(e)));
  return out;
}

std::vector<data::SparseAlignment> identity_alignments(const data::TrainingSet& set) {
  std::vector<data::SparseAlignment> out;
  out.reserve(static_cast<std::size_t>(set.size()));
  for (int e = 0; e < set.size(); ++e) out.push_back(data::identity_alignment(set.frames(e)));
  return out;
}

std::vector<data::SparseAlignment> path_alignments(std::span<const align::Path> paths,
                                                   const data::TrainingSet& set) {
  if (paths.size() != static_cast<std::size_t>(set.size())) throw Error("one path per copy of the set");
  std::vector<data::SparseAlignment> out;
  out.reserve(paths.size());
  for (int e = 0; e < set.size(); ++e) out.push_back(data::path_alignment(paths[e], set.frames(e)));
  return out;
}

}  // namespace dancepro::train
