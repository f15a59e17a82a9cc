#include "dancepro/train/dance_inference.hpp"

#include <torch/torch.h>

#include "dancepro/align/band.hpp"
#include "dancepro/align/dtw.hpp"
#include "dancepro/data/dance_set.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/affinity.hpp"
#include "dancepro/train/autocast.hpp"
#ifdef DANCEPRO_WITH_CUDA
#include "dancepro/align/dtw_cuda.hpp"
#endif

namespace dancepro::train {
namespace {


// frames × channels, frame-major → [1, channels, total] zero-padded, and the padding mask.
torch::Tensor channels_first(std::span<const float> values, int frames, int channels, int total) {
  if (values.size() != static_cast<std::size_t>(frames) * channels)
    throw Error("network input: " + std::to_string(values.size()) + " values are not " + std::to_string(frames) +
                " frames of " + std::to_string(channels) + " channels");
  const torch::Tensor frame_major =
      torch::from_blob(const_cast<float*>(values.data()), {frames, channels}, torch::kFloat32);
  torch::Tensor out = torch::zeros({1, channels, total}, torch::kFloat32);
  out[0].narrow(1, 0, frames).copy_(frame_major.t());
  return out;
}

torch::Tensor padding_mask(int frames, int total) {
  torch::Tensor padding = torch::ones({1, total}, torch::kBool);
  padding[0].narrow(0, 0, frames).fill_(false);
  return padding;
}

align::Path cpu_path(const torch::Tensor& block, int band_frames) {
  const torch::Tensor cost = block.to(torch::kFloat32).cpu().contiguous();
  const Eigen::Map<const align::CostMatrix<float>> map(cost.data_ptr<float>(), cost.size(0), cost.size(1));
  align::DtwOptions options;
  if (band_frames > 0) options.band = align::square_band(band_frames);
  return align::dtw(map, options).path;
}

#ifdef DANCEPRO_WITH_CUDA
align::Path cuda_path(const torch::Tensor& block) {
  const torch::Tensor cost = block.to(torch::kFloat32).contiguous().unsqueeze(0);
  const int frames = static_cast<int>(block.size(0));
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

// Eval mode and no gradients for one call; the module's mode is restored. A module already in
// eval mode is not written to, so that several threads may run one module (enhance --jobs).
class InferenceScope {
 public:
  explicit InferenceScope(torch::nn::Module& module) : module_(module), was_training_(module.is_training()) {
    if (was_training_) module_.eval();
  }
  ~InferenceScope() {
    if (was_training_) module_.train();
  }
  InferenceScope(const InferenceScope&) = delete;
  InferenceScope& operator=(const InferenceScope&) = delete;

 private:
  torch::nn::Module& module_;
  bool was_training_;
  torch::NoGradGuard no_grad_;
};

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

torch::Tensor predict_affinity(nn::AlignNet& net, std::span<const float> motion_features, std::span<const float> music,
                               int frames, const c10::Device& device, bool bf16) {
  if (frames < 1) throw Error("alignment: a dance needs at least one frame");
  InferenceScope scope(*net);
  // DESIGN §5.4: from the network's own reach on (T + 48 for the paper's encoders), rounded up
  // to 8 frames.
  const int total = (net->padding_independent_length(frames) + 7) / 8 * 8;
  const torch::Tensor motion = channels_first(motion_features, frames, data::kMotionFeatureChannels, total);
  const torch::Tensor melody = channels_first(music, frames, data::kMelBands, total);
  torch::Tensor affinity;
  {
    AutocastScope autocast(device, bf16);
    const nn::AlignLatents latents =
        net->forward(motion.to(device), melody.to(device), padding_mask(frames, total).to(device));
    affinity = nn::affinity(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32));
  }
  // Normalised with the padding in the tensor (its minimum is then 0, as in the authors' batch).
  return nn::minmax_normalise(affinity)[0].narrow(0, 0, frames).narrow(1, 0, frames).contiguous();
}

AlignmentPrediction predict_alignment(nn::AlignNet& net, std::span<const float> motion_features,
                                      std::span<const float> music, int frames, const c10::Device& device,
                                      bool bf16, const PathOptions& options) {
  if (options.band_frames < 0) throw Error("alignment: a DTW band is at least 0 frames wide");
  const torch::Tensor block = predict_affinity(net, motion_features, music, frames, device, bf16);
  AlignmentPrediction prediction;
#ifdef DANCEPRO_WITH_CUDA
  // The GPU kernel takes whole matrices; a banded path is computed on the host.
  prediction.path = options.dtw == DtwPlace::Cuda && options.band_frames == 0 ? cuda_path(block)
                                                                              : cpu_path(block, options.band_frames);
#else
  prediction.path = cpu_path(block, options.band_frames);
#endif
  if (options.keep_affinity) prediction.affinity = block.to(torch::kFloat32).cpu().contiguous();
  return prediction;
}

std::vector<float> enhance_directions(nn::EnhanceNet& net, std::span<const float> directions, int frames,
                                      const data::SparseAlignment& alignment, bool identity_padding,
                                      const c10::Device& device, bool bf16) {
  if (frames < 1) throw Error("enhancement: a dance needs at least one frame");
  if (alignment.frames != frames) throw Error("enhancement: the alignment is not of the dance's length");
  InferenceScope scope(*net);
  const int total = net->padding_independent_length(frames);
  const int factor = net->downsampling();
  const int latent = total / factor;
  torch::Tensor pooled = torch::zeros({1, latent, latent}, torch::kFloat32);
  data::add_pooled_alignment(alignment, total, factor, identity_padding,
                             std::span<float>(pooled.data_ptr<float>(), static_cast<std::size_t>(latent) * latent));
  torch::Tensor warped;
  if (net->residual())
    warped = channels_first(data::warp_frames(alignment, directions, data::kDirectionChannels), frames,
                            data::kDirectionChannels, total)
                 .to(device);
  torch::Tensor output;
  {
    AutocastScope autocast(device, bf16);
    output = net->forward(channels_first(directions, frames, data::kDirectionChannels, total).to(device),
                          pooled.to(device), padding_mask(frames, total).to(device), warped);
  }
  // [1, 60, T̄] → frames × 60.
  const torch::Tensor frame_major = output[0].narrow(1, 0, frames).t().to(torch::kFloat32).cpu().contiguous();
  return {frame_major.data_ptr<float>(), frame_major.data_ptr<float>() + frame_major.numel()};
}

}  // namespace dancepro::train
