// Training throughput of the two networks (DESIGN §5.6, §7): frames per second of one training
// step — forward, loss, backward and the Adam step — for the authors' alignment network
// (triplet loss) and enhancement network (L1 + velocity loss), on random inputs of the real
// shapes. With --cache, the time to assemble such a batch from a training cache (make_batch)
// is measured too, since the CPU does that while the GPU waits.
//   bench_training_torch --device cpu --batch 4 --frames 1000        (DESIGN §7's CPU baseline:
//                                                                       PyTorch 1,686 / 14,450)
//   bench_training_torch --device cuda --batch 64 --frames 3000 --precision bf16
// With --cache and --layout, real batches of the cache instead (the epoch's batches as
// train-align/train-enhance plan them, a sample of --sample of them spread over the epoch):
// real frames per second in the authors' padded layout or the bucketed one, the whole sample
// --reps times (min / median / max of the sample's rate):
//   bench_training_torch --cache train.safetensors --layout bucketed --batch 8 --frames 3000 --sample 8
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <torch/version.h>

#include "dancepro/data/batch.hpp"
#include "dancepro/data/cache.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/losses.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/train/autocast.hpp"
#include "dancepro/train/layout_losses.hpp"

namespace {

using namespace dancepro;
using Clock = std::chrono::steady_clock;

struct Settings {
  std::string device = "cpu";
  int batch = 4, frames = 1000, steps = 5, warmup = 1, threads = 0;
  std::string precision = "fp32";
  std::string cache;
  std::string layout;         // with --cache: padded | bucketed (real batches)
  std::string stage = "both";  // align | enhance | both
  int sample = 8, reps = 3, max_dances = 0;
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

// Real batches: `sample` batches of epoch 0 spread over it, planned as the trainers plan them
// (data::plan_batch with the network's padding-independent length), trained in turn; the
// sample's real frames over its seconds, `reps` times.
void bench_layout(const Settings& s, const c10::Device& device) {
  const data::TrainingSet set = data::prepare_training_set(
      data::select_subset(data::read_cache(s.cache), s.max_dances, 0), s.threads);
  data::BatchingOptions options;
  options.batch_size = s.batch;
  options.total_length = s.frames;
  options.layout = data::parse_batch_layout(s.layout, "--layout");
  const std::int64_t batches = data::batches_per_epoch(set.size(), s.batch);
  const int sample = static_cast<int>(std::min<std::int64_t>(s.sample, batches));
  const bool bf16 = s.precision == "bf16";
  // Wall time, and the process's CPU time: on a shared machine the CPU rate is the stable one.
  const auto cpu_seconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const auto report_rates = [&](const char* what, std::vector<double> rates, std::vector<double> cpu_rates, double real,
                                double padded) {
    std::sort(rates.begin(), rates.end());
    std::sort(cpu_rates.begin(), cpu_rates.end());
    std::printf("%-10s %s layout, %d of %lld batches of %d, T̄ %d: real frames/s min %.0f median %.0f max %.0f; "
                "per CPU-second min %.0f median %.0f max %.0f; %.0f real of %.0f computed frames (%.1f %% padding)\n",
                what, s.layout.c_str(), sample, static_cast<long long>(batches), s.batch, s.frames, rates.front(),
                rates[rates.size() / 2], rates.back(), cpu_rates.front(), cpu_rates[cpu_rates.size() / 2],
                cpu_rates.back(), real, padded, 100.0 * (1.0 - real / padded));
  };
  const auto run = [&](const char* what, auto&& needed, int multiple, auto&& step) {
    std::vector<data::BatchPlan> plans;
    for (int k = 0; k < sample; ++k)
      plans.push_back(data::plan_batch(set, 0, 0, k * batches / sample, options, needed, multiple));
    std::vector<double> rates, cpu_rates;
    double real = 0, padded = 0;
    step(plans.front());  // warm-up
    synchronise(device);
    for (int r = 0; r < s.reps; ++r) {
      double seconds = 0, cpu = 0;
      real = padded = 0;
      for (const auto& plan : plans) {
        const auto t0 = Clock::now();
        const double c0 = cpu_seconds();
        const auto [r_frames, p_frames] = step(plan);
        synchronise(device);
        seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        cpu += cpu_seconds() - c0;
        real += r_frames;
        padded += p_frames;
      }
      rates.push_back(real / seconds);
      cpu_rates.push_back(real / cpu);
    }
    report_rates(what, rates, cpu_rates, real, padded);
  };
  if (s.stage != "enhance") {
    torch::manual_seed(0);
    nn::AlignNet net(nn::AlignNetConfig{});
    net->to(device);
    torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
    at::Generator negatives = at::detail::createCPUGenerator(1);
    run("align", [&](int frames) { return net->padding_independent_length(frames); }, 8, [&](const data::BatchPlan& plan) {
      const data::Batch b = data::make_batch(set, plan.examples, plan.windows, data::align_request(plan.padded_length));
      adam.zero_grad();
      torch::Tensor loss;
      {
        train::AutocastScope autocast(device, bf16);
        const auto latents = net->forward(b.motion_features.to(device), b.music.to(device), b.padding.to(device));
        loss = train::reference_triplet_loss(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32),
                                             b.anchors.to(device), negatives, {}, s.frames);
      }
      loss.backward();
      adam.step();
      return std::make_pair(static_cast<double>(b.real_frames), static_cast<double>(b.padding.numel()));
    });
  }
  if (s.stage != "align") {
    torch::manual_seed(0);
    nn::EnhanceNet net(nn::EnhanceNetConfig{});
    net->to(device);
    torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
    run("enhance", [&](int frames) { return net->padding_independent_length(frames); }, net->downsampling(),
        [&](const data::BatchPlan& plan) {
          const data::Batch b = data::make_batch(set, plan.examples, plan.windows,
                                                 data::enhance_request(plan.padded_length, net->downsampling(), false));
          adam.zero_grad();
          torch::Tensor loss;
          {
            train::AutocastScope autocast(device, bf16);
            const auto padding = b.padding.to(device);
            const auto target = b.professional_directions.to(device);
            const auto out = net->forward(b.amateur_directions.to(device), b.alignment.to(device), padding).to(torch::kFloat32);
            loss = train::reference_reconstruction_loss(out, target, padding, s.frames) +
                   train::reference_velocity_loss(out, target, b.bone_lengths.to(device), padding, s.frames);
          }
          loss.backward();
          adam.step();
          return std::make_pair(static_cast<double>(b.real_frames), static_cast<double>(b.padding.numel()));
        });
  }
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
  app.add_option("--layout", s.layout, "with --cache: train real batches of the cache in this layout")
      ->check(CLI::IsMember({"padded", "bucketed"}));
  app.add_option("--stage", s.stage, "with --layout: align, enhance or both")->check(CLI::IsMember({"align", "enhance", "both"}));
  app.add_option("--sample", s.sample, "with --layout: batches of the epoch to train (spread over it)");
  app.add_option("--reps", s.reps, "with --layout: times the sample is trained (min/median/max)");
  app.add_option("--max-dances", s.max_dances, "with --layout: at most this many dances of the cache (0: all)");
  return io::run_tool(app, argc, argv, [&] {
    const c10::Device device = nn::parse_device(s.device);
    const int threads = nn::set_torch_threads(s.threads);
    std::printf("device %s, %d CPU threads, LibTorch %s\n", device.str().c_str(), threads, TORCH_VERSION);
    if (!s.layout.empty()) {
      if (s.cache.empty()) throw Error("--layout needs --cache");
      bench_layout(s, device);
      return 0;
    }
    bench_align(s, device);
    bench_enhance(s, device);
    if (!s.cache.empty()) bench_batches(s);
    return 0;
  });
}
