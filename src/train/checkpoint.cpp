#include "dancepro/train/checkpoint.hpp"

#include <torch/torch.h>

#include <fstream>
#include <mutex>
#include <sstream>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

constexpr const char* kFormat = "dancepro-checkpoint-1";

at::Tensor generator_state(at::Generator generator) {  // a handle: the copy shares the state
  std::lock_guard<std::mutex> lock(generator.mutex());
  return generator.get_state();
}

void set_generator_state(at::Generator& generator, const at::Tensor& state) {
  std::lock_guard<std::mutex> lock(generator.mutex());
  generator.set_state(state.cpu());  // generator states are CPU byte tensors on every device
}

torch::serialize::InputArchive open(std::istream& in, const std::filesystem::path& path, const c10::Device& device) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(in, device);
    c10::IValue format;
    if (!archive.try_read("format", format) || !format.isString() ||
        format.toStringRef() != kFormat)
      throw Error(path.string(), "not a dancepro checkpoint");
  } catch (const c10::Error& e) {
    throw Error(path.string(), std::string("unreadable checkpoint: ") + e.what_without_backtrace());
  }
  return archive;
}

torch::serialize::InputArchive open(const std::filesystem::path& path, const c10::Device& device) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the checkpoint");
  return open(in, path, device);
}

std::string read_string(torch::serialize::InputArchive& archive, const std::string& key) {
  c10::IValue value;
  archive.read(key, value);
  return value.toStringRef();
}

}  // namespace

std::vector<NamedGenerator> default_generators(const c10::Device& device) {
  std::vector<NamedGenerator> generators = {
      {"torch.cpu", at::globalContext().defaultGenerator(c10::DeviceType::CPU)}};
  if (device.is_cuda())
    generators.emplace_back("torch.cuda", at::globalContext().defaultGenerator(device));
  return generators;
}

void save_checkpoint(const std::filesystem::path& path, const torch::nn::Module& model,
                     const torch::optim::Optimizer& optimizer, const TrainingProgress& progress,
                     const std::string& config_yaml, std::span<const NamedGenerator> generators) {
  torch::serialize::OutputArchive archive;
  archive.write("format", c10::IValue(std::string(kFormat)));
  archive.write("config", c10::IValue(config_yaml));
  archive.write("progress.stage", c10::IValue(progress.stage));
  archive.write("progress.best_metric", c10::IValue(progress.best_metric));
  archive.write("progress.counters",
                torch::tensor({progress.epoch, progress.next_batch, progress.step,
                               progress.best_epoch}, torch::kInt64));
  archive.write("progress.seconds",
                torch::tensor({progress.best_score, progress.train_seconds}, torch::kFloat64));
  std::string sum_names;
  std::vector<double> sums;
  for (const auto& [name, value] : progress.epoch_sums) {
    sum_names += name + '\n';
    sums.push_back(value);
  }
  archive.write("progress.epoch_sum_names", c10::IValue(sum_names));
  archive.write("progress.epoch_sums", torch::tensor(sums, torch::kFloat64));
  torch::serialize::OutputArchive model_archive, optimizer_archive;
  model.save(model_archive);
  optimizer.save(optimizer_archive);
  archive.write("model", model_archive);
  archive.write("optimizer", optimizer_archive);
  for (const auto& [name, generator] : generators)
    archive.write("generator." + name, generator_state(generator));

  io::AtomicFile file(path);
  archive.save_to(file.stream());
  file.commit();
}

namespace {

TrainingProgress restore(torch::serialize::InputArchive& archive, const std::filesystem::path& path,
                         torch::nn::Module& model, torch::optim::Optimizer& optimizer,
                         std::span<const NamedGenerator> generators) {
  TrainingProgress progress;
  try {
    progress.stage = read_string(archive, "progress.stage");
    // Checkpoints written before the metric was recorded have none (epoch_loop.cpp then
    // compares the next score with their best as before).
    c10::IValue best_metric;
    if (archive.try_read("progress.best_metric", best_metric)) progress.best_metric = best_metric.toStringRef();
    torch::Tensor counters, seconds;
    archive.read("progress.counters", counters);
    archive.read("progress.seconds", seconds);
    counters = counters.cpu();
    seconds = seconds.cpu();
    progress.epoch = counters[0].item<std::int64_t>();
    progress.next_batch = counters[1].item<std::int64_t>();
    progress.step = counters[2].item<std::int64_t>();
    progress.best_epoch = counters[3].item<std::int64_t>();
    progress.best_score = seconds[0].item<double>();
    progress.train_seconds = seconds[1].item<double>();
    torch::Tensor sums;
    archive.read("progress.epoch_sums", sums);
    sums = sums.cpu();
    std::istringstream names(read_string(archive, "progress.epoch_sum_names"));
    std::string sum_name;
    for (std::int64_t i = 0; std::getline(names, sum_name); ++i) {
      if (i >= sums.numel()) throw Error(path.string(), "checkpoint epoch sums are inconsistent");
      progress.epoch_sums.emplace_back(sum_name, sums[i].item<double>());
    }

    torch::serialize::InputArchive model_archive, optimizer_archive;
    archive.read("model", model_archive);
    archive.read("optimizer", optimizer_archive);
    model.load(model_archive);
    optimizer.load(optimizer_archive);
    for (const auto& [name, generator] : generators) {
      torch::Tensor state;
      if (!archive.try_read("generator." + name, state))
        throw Error(path.string(), "checkpoint has no state for generator '" + name + "'");
      at::Generator g = generator;
      set_generator_state(g, state);
    }
  } catch (const c10::Error& e) {
    throw Error(path.string(), std::string("checkpoint does not fit this model or optimiser: ") +
                                   e.what_without_backtrace());
  }
  return progress;
}

}  // namespace

TrainingProgress load_checkpoint(const std::filesystem::path& path, torch::nn::Module& model,
                                 torch::optim::Optimizer& optimizer,
                                 std::span<const NamedGenerator> generators,
                                 const c10::Device& device) {
  torch::serialize::InputArchive archive = open(path, device);
  return restore(archive, path, model, optimizer, generators);
}

TrainingProgress load_checkpoint_bytes(const std::string& bytes, const std::filesystem::path& path,
                                       torch::nn::Module& model, torch::optim::Optimizer& optimizer,
                                       std::span<const NamedGenerator> generators, const c10::Device& device) {
  std::istringstream in(bytes);
  torch::serialize::InputArchive archive = open(in, path, device);
  return restore(archive, path, model, optimizer, generators);
}

std::string checkpoint_config(const std::filesystem::path& path) {
  torch::serialize::InputArchive archive = open(path, c10::Device(c10::DeviceType::CPU));
  return read_string(archive, "config");
}

}  // namespace dancepro::train
