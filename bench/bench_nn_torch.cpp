// Benchmarks of the two networks (DESIGN §7 baselines): one forward pass at full length, and the
// training step rate (forward + loss + backward + Adam) in frames per second.
//
//   bench_nn_torch align-forward   [--frames 2878] [--total 3000] [--threads 2] [--reps 5]
//   bench_nn_torch align-parts     (the same, per tower part: convs, transformer, affinity)
//   bench_nn_torch enhance-forward [--frames 2880] [--total 2880] [--threads 1] [--reps 5]
//   bench_nn_torch align-train     [--batch 4] [--total 1000] [--threads 2] [--reps 5]
//   bench_nn_torch enhance-train   [--batch 4] [--total 1000] [--threads 2] [--reps 5]
//   --device cpu|cuda (default cpu)
//
// Each prints the wall and CPU time of every repetition after one warm-up and their
// min / median / max.
// align-forward runs both encoders and the affinity over the whole padded [T̄, T̄] plus its
// min–max normalisation, as the authors' test phase does.
#include <ATen/CPUGeneratorImpl.h>
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "dancepro/io/tool.hpp"
#include "dancepro/nn/affinity.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/band_attention.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/losses.hpp"

namespace {

using dancepro::nn::AlignNet;
using dancepro::nn::EnhanceNet;

struct Options {
  std::string device = "cpu";
  int threads = 2;
  int reps = 5;
  std::int64_t frames = 0;  // real length; 0: the subcommand's default
  std::int64_t total = 0;   // padded length T̄
  std::int64_t batch = 4;
};

void synchronize(const c10::Device& device) {
  if (device.is_cuda()) torch::cuda::synchronize();
}

struct Summary {
  double min, median, max;
};

Summary summarise(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {values.front(), values[values.size() / 2], values.back()};
}

// Runs `step` once to warm up, then `reps` times; prints each run's wall and process CPU time
// (all threads; the stable figure on a shared machine) and the min / median / max of both.
void time_it(const char* what, int reps, const c10::Device& device, double frames_per_step,
             const std::function<void()>& step) {
  step();
  synchronize(device);
  std::vector<double> wall, cpu;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    step();
    synchronize(device);
    cpu.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::printf("%s rep %d: wall %.4f s, cpu %.4f s\n", what, r, wall.back(), cpu.back());
  }
  const Summary w = summarise(wall), c = summarise(cpu);
  std::printf("%s: wall min %.4f / median %.4f / max %.4f s; cpu min %.4f / median %.4f / max %.4f s",
              what, w.min, w.median, w.max, c.min, c.median, c.max);
  if (frames_per_step > 0) std::printf("; %.0f frames/s at the wall median", frames_per_step / w.median);
  std::printf("\n");
}

torch::Tensor padding_for(std::int64_t batch, std::int64_t frames, std::int64_t total,
                          const c10::Device& device) {
  return dancepro::nn::padding_mask(torch::full({batch}, frames, torch::kLong), total).to(device);
}

// A network of the authors' default sizes on `device`, in training or eval mode.
template <class Net, class Config>
Net default_network(const c10::Device& device, bool train) {
  Net net(Config{});
  net->to(device);
  net->train(train);
  return net;
}

// Random alignment-network inputs: [batch, 126 | 80, total], `frames` real.
struct AlignInputs {
  torch::Tensor motion, music, padding;
};
AlignInputs align_inputs(std::int64_t batch, std::int64_t frames, std::int64_t total,
                         const c10::Device& device) {
  return {torch::rand({batch, 126, total}, device), torch::randn({batch, 80, total}, device),
          padding_for(batch, frames, total, device)};
}

void align_forward(const Options& o, const c10::Device& device) {
  auto net = default_network<AlignNet, dancepro::nn::AlignNetConfig>(device, false);
  const AlignInputs in = align_inputs(1, o.frames ? o.frames : 2878, o.total ? o.total : 3000, device);
  torch::NoGradGuard no_grad;
  time_it("align forward (encoders)", o.reps, device, 0, [&] { net(in.motion, in.music, in.padding); });
  time_it("align forward (encoders + affinity + min-max)", o.reps, device, 0, [&] {
    const auto latents = net(in.motion, in.music, in.padding);
    dancepro::nn::minmax_normalise(dancepro::nn::affinity(latents.motion, latents.music));
  });
}

// Where the alignment forward spends its time: each tower's convs and transformer alone.
void align_parts(const Options& o, const c10::Device& device) {
  const std::int64_t total = o.total ? o.total : 3000;
  auto net = default_network<AlignNet, dancepro::nn::AlignNetConfig>(device, false);
  const AlignInputs in = align_inputs(1, o.frames ? o.frames : 2878, total, device);
  const torch::Tensor& motion = in.motion;
  const torch::Tensor& padding = in.padding;
  torch::NoGradGuard no_grad;
  auto& tower = net->motion_enc;
  const auto convs = [&] {
    torch::Tensor x = motion;
    for (const auto& block : *tower->convs) x = block->as<dancepro::nn::ConvBlock>()->forward(x);
    return x;
  };
  const torch::Tensor latent = convs().transpose(1, 2).contiguous();
  time_it("motion convs", o.reps, device, 0, [&] { convs(); });
  time_it("motion transformer", o.reps, device, 0,
          [&] { tower->transformer(latent, tower->latent_band(), padding); });
  const torch::Tensor q = torch::randn({1, 4, total, 32}, device);
  time_it("band attention alone", o.reps, device, 0, [&] {
    dancepro::nn::band_attention(q, q, q, tower->latent_band(), padding, 0.0, false);
  });
  const auto latents = net(motion, in.music, padding);
  time_it("affinity in float64", o.reps, device, 0, [&] {
    dancepro::nn::affinity(latents.motion, latents.music, torch::kFloat64);
  });
  time_it("affinity in float32", o.reps, device, 0, [&] {
    dancepro::nn::affinity(latents.motion, latents.music, torch::kFloat32);
  });
  time_it("affinity + min-max", o.reps, device, 0, [&] {
    dancepro::nn::minmax_normalise(dancepro::nn::affinity(latents.motion, latents.music));
  });
}

void enhance_forward(const Options& o, const c10::Device& device) {
  const std::int64_t T = o.frames ? o.frames : 2880, total = o.total ? o.total : 2880;
  auto net = default_network<EnhanceNet, dancepro::nn::EnhanceNetConfig>(device, false);
  const torch::Tensor directions = torch::randn({1, 60, total}, device);
  const torch::Tensor alignment =
      torch::eye(total / net->downsampling(), device).unsqueeze(0);  // pooled identity
  const torch::Tensor padding = padding_for(1, T, total, device);
  torch::NoGradGuard no_grad;
  time_it("enhance forward", o.reps, device, 0, [&] { net(directions, alignment, padding); });
}

void align_train(const Options& o, const c10::Device& device) {
  const std::int64_t total = o.total ? o.total : 1000, B = o.batch;
  auto net = default_network<AlignNet, dancepro::nn::AlignNetConfig>(device, true);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  const AlignInputs in = align_inputs(B, total, total, device);
  const torch::Tensor anchors = torch::arange(total, torch::kLong).expand({B, total}).contiguous();
  at::Generator generator = at::detail::createCPUGenerator(0);
  time_it("align train step", o.reps, device, static_cast<double>(B * total), [&] {
    adam.zero_grad();
    const auto latents = net(in.motion, in.music, in.padding);
    dancepro::nn::triplet_alignment_loss(latents.motion, latents.music, anchors, generator).backward();
    adam.step();
  });
}

void enhance_train(const Options& o, const c10::Device& device) {
  const std::int64_t total = o.total ? o.total : 1000, B = o.batch;
  auto net = default_network<EnhanceNet, dancepro::nn::EnhanceNetConfig>(device, true);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  const std::int64_t padded = (total + 7) / 8 * 8;
  const torch::Tensor amateur = torch::randn({B, 60, padded}, device);
  const torch::Tensor professional = torch::randn({B, 60, padded}, device);
  const torch::Tensor alignment = torch::eye(padded / 8, device).expand({B, padded / 8, padded / 8});
  const torch::Tensor padding = padding_for(B, total, padded, device);
  const torch::Tensor lengths = (torch::rand({20}) + 1).to(device);
  time_it("enhance train step", o.reps, device, static_cast<double>(B * total), [&] {
    adam.zero_grad();
    const torch::Tensor out = net(amateur, alignment, padding);
    (dancepro::nn::reconstruction_loss(out, professional, padding) +
     dancepro::nn::velocity_loss(out, professional, lengths, padding))
        .backward();
    adam.step();
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmarks of the alignment and enhancement networks"};
  app.require_subcommand(1);
  app.fallthrough();  // the options below may follow the subcommand
  Options o;
  app.add_option("--device", o.device, "cpu or cuda");
  app.add_option("--threads", o.threads, "LibTorch intra-op threads");
  app.add_option("--reps", o.reps, "timed repetitions after one warm-up");
  app.add_option("--frames", o.frames, "real length T");
  app.add_option("--total", o.total, "padded length T-bar");
  app.add_option("--batch", o.batch, "batch size (training)");
  bool show_config = false;
  app.add_flag("--show-config", show_config, "print LibTorch's build configuration");
  struct Job {
    const char* name;
    void (*run)(const Options&, const c10::Device&);
  };
  const Job jobs[] = {{"align-forward", align_forward},
                      {"align-parts", align_parts},
                      {"enhance-forward", enhance_forward},
                      {"align-train", align_train},
                      {"enhance-train", enhance_train}};
  for (const Job& job : jobs) app.add_subcommand(job.name, job.name);
  return dancepro::io::run_tool(app, argc, argv, [&] {
    const c10::Device device = dancepro::nn::parse_device(o.device);
    std::printf("threads: %d\n", dancepro::nn::set_torch_threads(o.threads));
    if (show_config) std::printf("%s\n", at::show_config().c_str());
    torch::manual_seed(0);
    for (const Job& job : jobs)
      if (app.got_subcommand(job.name)) job.run(o, device);
    return 0;
  });
}
