// Training throughput of the two networks (DESIGN §5.6, §7): frames per second of one training
// step — forward, loss, backward and the Adam step — for the authors' alignment network
// (triplet loss) and enhancement network (L1 + velocity loss), on random inputs of the real
// shapes. With --cache, the time to assemble such a batch from a training cache (make_batch)
// is measured too, since the CPU does that while the GPU waits.
//   bench_training_torch --device cpu --batch 4 --frames 1000        (DESIGN §7's CPU baseline:
//                                                                       PyTorch 1,686 / 14,450)
//   bench_training_torch --device cuda --batch 64 --frames 3000 --precision bf16
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <torch/version.h>

#include "dancepro/data/batch.hpp"
#include "dancepro/data/cache.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/losses.hpp"
#include "dancepro/train/autocast.hpp"

namespace {

using namespace dancepro;
using Clock = std::chrono::steady_clock;

struct Settings {
  std::string device = "cpu";
  int batch = 4, frames = 1000, steps = 5, warmup = 1, threads = 0;
  std::string precision = "fp32";
  std::string cache;
};

void synchronise(const c10::Device& device) {
  if (device.is_cuda()) torch::cuda::synchronize(device.index() < 0 ? 0 : device.index());
}

// Seconds per step of `step` after `warmup` untimed steps (the median of the timed ones).
template <class Step>
double seconds_per_step(const Settings& s, const c10::Device& device, const Step& step) {
  for (int i = 0; i < s.warmup; ++i) step();
  synchronise(device);
  std::vector<double> times;
  for (int i = 0; i < s.steps; ++i) {
    const auto t0 = Clock::now();
    step();
    synchronise(device);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

void report(const char* what, const Settings& s, double seconds) {
  std::printf("%-28s batch %d x %d frames, %s: %.3f s/step, %.0f frames/s\n", what, s.batch, s.frames,
              s.precision.c_str(), seconds, s.batch * s.frames / seconds);
}

void bench_align(const Settings& s, const c10::Device& device) {
  torch::manual_seed(0);
  nn::AlignNet net(nn::AlignNetConfig{});
  net->to(device);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  at::Generator negatives = at::detail::createCPUGenerator(1);
  const auto options = torch::TensorOptions(device);
  const auto motion = torch::rand({s.batch, 126, s.frames}, options);
  const auto music = torch::rand({s.batch, 80, s.frames}, options);
  const auto padding = torch::zeros({s.batch, s.frames}, options.dtype(torch::kBool));
  const auto anchors = torch::randint(s.frames, {s.batch, s.frames}, options.dtype(torch::kInt64));
  const double seconds = seconds_per_step(s, device, [&] {
    adam.zero_grad();
    torch::Tensor loss;
    {
      train::AutocastScope autocast(device, s.precision == "bf16");
      const auto latents = net->forward(motion, music, padding);
      loss = nn::triplet_alignment_loss(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32), anchors, negatives);
    }
    loss.backward();
    adam.step();
  });
  report("align (triplet)", s, seconds);
}

void bench_enhance(const Settings& s, const c10::Device& device) {
  torch::manual_seed(0);
  nn::EnhanceNet net(nn::EnhanceNetConfig{});
  net->to(device);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  const auto options = torch::TensorOptions(device);
  const int latent = s.frames / net->downsampling();
  const auto amateur = torch::nn::functional::normalize(torch::randn({s.batch, 60, s.frames}, options));
  const auto target = torch::nn::functional::normalize(torch::randn({s.batch, 60, s.frames}, options));
  const auto alignment = torch::eye(latent, options).unsqueeze(0).expand({s.batch, latent, latent}).contiguous();
  const auto padding = torch::zeros({s.batch, s.frames}, options.dtype(torch::kBool));
  const auto lengths = torch::full({s.batch, 20}, 3.0, options);
  const double seconds = seconds_per_step(s, device, [&] {
    adam.zero_grad();
    torch::Tensor loss;
    {
      train::AutocastScope autocast(device, s.precision == "bf16");
      const auto out = net->forward(amateur, alignment, padding).to(torch::kFloat32);
      loss = nn::reconstruction_loss(out, target, padding) + nn::velocity_loss(out, target, lengths, padding);
    }
    loss.backward();
    adam.step();
  });
  report("enhance (L1 + velocity)", s, seconds);
}

void bench_batches(const Settings& s) {
  const data::TrainingSet set = data::prepare_training_set(data::read_cache(s.cache), s.threads);
  const int total = s.frames / 8 * 8;
  std::vector<int> examples;
  std::vector<data::CropWindow> windows;
  for (int b = 0; b < s.batch; ++b) {
    const int e = b % set.size();
    examples.push_back(e);
    windows.push_back(data::crop_window(set.frames(e), total, true, 0, 0, e));
  }
  const c10::Device cpu(c10::kCPU);
  data::BatchRequest both = data::align_request(total);
  both.enhance = true;
  const double seconds = seconds_per_step(s, cpu, [&] { data::make_batch(set, examples, windows, both); });
  std::printf("%-28s batch %d x %d frames: %.3f s/batch (both stages' tensors, on the CPU)\n", "make_batch", s.batch,
              total, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Training-step throughput of the alignment and enhancement networks (frames/s)."};
  Settings s;
  app.add_option("--device", s.device, "cpu, cuda or cuda:N");
  app.add_option("--batch", s.batch, "sequences per step");
  app.add_option("--frames", s.frames, "frames per sequence (a multiple of 8)");
  app.add_option("--steps", s.steps, "timed steps (the median is reported)");
  app.add_option("--warmup", s.warmup, "untimed steps first");
  app.add_option("--threads", s.threads, "CPU threads (0: all cores)");
  app.add_option("--precision", s.precision, "bf16 autocast (CUDA only) or fp32")->check(CLI::IsMember({"fp32", "bf16"}));
  app.add_option("--cache", s.cache, "also time make_batch on this training cache");
  return io::run_tool(app, argc, argv, [&] {
    const c10::Device device = nn::parse_device(s.device);
    const int threads = nn::set_torch_threads(s.threads);
    std::printf("device %s, %d CPU threads, LibTorch %s\n", device.str().c_str(), threads, TORCH_VERSION);
    bench_align(s, device);
    bench_enhance(s, device);
    if (!s.cache.empty()) bench_batches(s);
    return 0;
  });
}
