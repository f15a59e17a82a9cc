#include "dancepro/train/alignment_paths.hpp"

#include <torch/torch.h>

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

// DESIGN §5.4: the stride-1 encoders need T̄ ≥ T + 48 for padding-independent outputs.
int padded_length(int frames) { return (frames + 48 + 7) / 8 * 8; }

align::Path cpu_path(const torch::Tensor& normalised, int frames) {
  const torch::Tensor block = normalised.narrow(0, 0, frames).narrow(1, 0, frames).to(torch::kFloat32).cpu().contiguous();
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
  const bool was_training = net->is_training();
  net->eval();
  torch::NoGradGuard no_grad;
  std::vector<align::Path> paths;
  paths.reserve(set.size());
  io::Progress bar(label, set.size(), "dances");
  for (int e = 0; e < set.size(); ++e) {
    const int frames = set.frames(e);
    const int examples[] = {e};
    const data::CropWindow windows[] = {{0, frames}};
    const data::Batch batch = data::make_batch(set, examples, windows, data::align_request(padded_length(frames)));
    torch::Tensor affinity;
    {
      AutocastScope autocast(device, bf16);
      const nn::AlignLatents latents = net->forward(batch.motion_features.to(device), batch.music.to(device), batch.padding.to(device));
      affinity = nn::affinity(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32));
    }
    const torch::Tensor normalised = nn::minmax_normalise(affinity)[0];
#ifdef DANCEPRO_WITH_CUDA
    paths.push_back(dtw == DtwPlace::Cuda ? cuda_path(normalised, frames) : cpu_path(normalised, frames));
#else
    (void)dtw;
    paths.push_back(cpu_path(normalised, frames));
#endif
    bar.advance();
  }
  bar.finish();
  if (was_training) net->train();
  return paths;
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
