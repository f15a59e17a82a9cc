#include "dancepro/train/training_config.hpp"

#include <charconv>
#include <cmath>

#include "dancepro/data/batch.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

// A double as a message shows it (shortest round trip, "nan", "inf").
std::string io_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

void add_data(io::ConfigSchema& s, DataConfig& c) {
  s.emplace_back("data.train", &c.train, "training cache (make-cache), a safetensors file");
  s.emplace_back("data.val", &c.val, "validation cache");
  s.emplace_back("data.total_length", &c.total_length,
                 "frames per training pair: padded or cropped to this (the authors: 3000)");
  s.emplace_back("data.random_crop", &c.random_crop,
                 "crop longer pairs at a random offset per epoch (false: keep their start)");
  s.emplace_back("data.layout", &c.layout,
                 "bucketed: batches of similar lengths, each padded only as far as it needs, the "
                 "loss still the authors' at total_length; padded: the authors' batches, all "
                 "padded to total_length",
                 std::vector<std::string>{"bucketed", "padded"});
  s.emplace_back("data.bucket_pool", &c.bucket_pool,
                 "bucketed: batches per pool of shuffled pairs that is sorted by length");
  s.emplace_back("data.max_dances", &c.max_dances,
                 "train on at most this many professional dances, spread evenly (0: all)");
  s.emplace_back("data.max_copies", &c.max_copies,
                 "amateur copies per professional dance (0: all, the authors: 4)");
  s.emplace_back("data.professional_copies", &c.professional_copies,
                 "also train on every professional dance as its own copy, timed as itself (ours; the "
                 "authors train on amateur copies only)");
  s.emplace_back("data.max_val_copies", &c.max_val_copies,
                 "validate on at most this many copies, spread evenly (0: all)");
}

void add_optimiser(io::ConfigSchema& s, OptimiserConfig& c) {
  s.emplace_back("optimiser.lr", &c.lr, "Adam learning rate (no schedule)");
  s.emplace_back("optimiser.beta1", &c.beta1, "Adam beta1");
  s.emplace_back("optimiser.beta2", &c.beta2, "Adam beta2");
  s.emplace_back("optimiser.eps", &c.eps, "Adam epsilon");
  s.emplace_back("optimiser.weight_decay", &c.weight_decay, "L2 penalty (the authors: none)");
}

void add_schedule(io::ConfigSchema& s, ScheduleConfig& c) {
  s.emplace_back("training.epochs", &c.epochs, "epochs over the training pairs");
  s.emplace_back("training.batch_size", &c.batch_size, "pairs per step (the last batch may be smaller)");
  s.emplace_back("training.seed", &c.seed,
                 "seeds the weights, data order, crops, dropout and triplet negatives");
  s.emplace_back("training.validate_every", &c.validate_every,
                 "epochs between validations (0: only after the last epoch)");
  s.emplace_back("training.checkpoint_every_s", &c.checkpoint_every_s,
                 "seconds between 'last' checkpoints inside an epoch");
  s.emplace_back("training.time_limit_s", &c.time_limit_s,
                 "stop cleanly with a checkpoint after this many seconds; resume later (0: none)");
  s.emplace_back("training.stop_after_steps", &c.stop_after_steps,
                 "stop cleanly with a checkpoint after this many steps of this process (0: none)");
  s.emplace_back("training.device", &c.device, "cpu, cuda or cuda:N");
  s.emplace_back("training.threads", &c.threads, "LibTorch intra-op threads (0: all cores)");
  s.emplace_back("training.bf16", &c.bf16, "bf16 autocast of the forward pass on CUDA");
  s.emplace_back("training.init_model", &c.init_model,
                 "a model file of this network whose weights start a new run (\"\": random init)");
  s.emplace_back("training.dist_timeout_s", &c.dist_timeout_s,
                 "data-parallel runs: seconds a rank waits for the others (a step, rank 0's validation) "
                 "before failing");
}

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw Error(path + ": " + message);
}

// Upper bounds that no real run comes near, so that a mistyped value fails at the start with
// its range instead of as an allocation or an overflow later.
constexpr std::int64_t kMaxEpochs = 1'000'000;
constexpr std::int64_t kMaxBatch = 65'536;
constexpr std::int64_t kMaxFrames = 65'536;  // T̄ of one pair (AIST++: at most 2,878)
constexpr std::int64_t kMaxThreads = 4'096;

template <class Int>
void check_range(const std::string& path, Int value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi)
    fail(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(value));
}

void check_not_negative(const std::string& path, std::int64_t value) {
  if (value < 0) fail(path, "must be 0 or more, got " + std::to_string(value));
}

void check_positive_finite(const std::string& path, double value) {
  if (!(value > 0 && std::isfinite(value))) fail(path, "must be a positive finite number, got " + io_text(value));
}

void validate_common(const DataConfig& d, const OptimiserConfig& o, const ScheduleConfig& s) {
  if (d.train.empty()) fail("data.train", "needs a cache file");
  check_range("data.total_length", d.total_length, 8, kMaxFrames);
  data::parse_batch_layout(d.layout);
  check_range("data.bucket_pool", d.bucket_pool, 1, kMaxEpochs);
  check_not_negative("data.max_dances", d.max_dances);
  check_not_negative("data.max_copies", d.max_copies);
  check_not_negative("data.max_val_copies", d.max_val_copies);
  check_positive_finite("optimiser.lr", o.lr);
  if (!(o.beta1 >= 0 && o.beta1 < 1)) fail("optimiser.beta1", "must be in [0, 1), got " + io_text(o.beta1));
  if (!(o.beta2 >= 0 && o.beta2 < 1)) fail("optimiser.beta2", "must be in [0, 1), got " + io_text(o.beta2));
  check_positive_finite("optimiser.eps", o.eps);
  if (!(o.weight_decay >= 0 && std::isfinite(o.weight_decay)))
    fail("optimiser.weight_decay", "must be 0 or a positive finite number, got " + io_text(o.weight_decay));
  check_range("training.batch_size", s.batch_size, 1, kMaxBatch);
  check_range("training.validate_every", s.validate_every, 0, kMaxEpochs);
  check_positive_finite("training.checkpoint_every_s", s.checkpoint_every_s);
  if (!(s.time_limit_s >= 0 && std::isfinite(s.time_limit_s)))
    fail("training.time_limit_s", "must be 0 (no limit) or a positive finite number, got " + io_text(s.time_limit_s));
  check_not_negative("training.stop_after_steps", s.stop_after_steps);
  check_range("training.threads", s.threads, 0, kMaxThreads);
  check_positive_finite("training.dist_timeout_s", s.dist_timeout_s);
}

}  // namespace

io::ConfigSchema align_training_schema(AlignTrainingConfig& c) {
  io::ConfigSchema s = nn::align_net_schema(c.model);
  s.emplace_back("loss.corr_w", &c.loss.corr_w, "weight of the triplet loss");
  s.emplace_back("loss.margin", &c.loss.margin, "triplet margin (nn.TripletMarginLoss)");
  s.emplace_back("loss.eps", &c.loss.eps, "triplet distance epsilon");
  add_data(s, c.data);
  add_optimiser(s, c.optimiser);
  add_schedule(s, c.training);
  return s;
}

io::ConfigSchema enhance_training_schema(EnhanceTrainingConfig& c) {
  io::ConfigSchema s = nn::enhance_net_schema(c.model);
  s.emplace_back("loss.rec_w", &c.loss.rec_w, "weight of the L1 loss on directions");
  s.emplace_back("loss.velo_w", &c.loss.velo_w,
                 "weight of the velocity loss on FK positions (the authors' README: 1)");
  add_data(s, c.data);
  add_optimiser(s, c.optimiser);
  add_schedule(s, c.training);
  s.emplace_back("finetune.epochs", &c.finetune.epochs,
                 "epochs on the alignment network's DTW paths after training.epochs (0: none)");
  s.emplace_back("finetune.alignment_model", &c.finetune.alignment_model,
                 "the alignment network (train-align's model.safetensors); also gives the "
                 "pipeline's validation PoseError");
  s.emplace_back("finetune.dtw", &c.finetune.dtw, "where the DTW paths are computed",
                 std::vector<std::string>{"auto", "cpu", "cuda"});
  s.emplace_back("finetune.paths_file", &c.finetune.paths_file,
                 "another run's finetune_paths.safetensors (same alignment network) to reuse when it holds "
                 "these copies and this method (\"\": compute them)");
  return s;
}

void validate(const AlignTrainingConfig& c) {
  nn::validate(c.model);
  validate_common(c.data, c.optimiser, c.training);
  // Zero epochs would train nothing and write no model (issue 16, defect 6).
  check_range("training.epochs", c.training.epochs, 1, kMaxEpochs);
  check_range("data.total_length", c.data.total_length, 56, kMaxFrames);  // the triplet needs T̄ ≥ 4, the convs 48 more
  check_positive_finite("loss.corr_w", c.loss.corr_w);
  if (!(c.loss.margin >= 0 && std::isfinite(c.loss.margin)))
    fail("loss.margin", "must be 0 or a positive finite number, got " + io_text(c.loss.margin));
}

void validate(const EnhanceTrainingConfig& c) {
  nn::validate(c.model);
  validate_common(c.data, c.optimiser, c.training);
  check_range("training.epochs", c.training.epochs, 0, kMaxEpochs);
  check_range("finetune.epochs", c.finetune.epochs, 0, kMaxEpochs);
  if (c.training.epochs + c.finetune.epochs < 1)
    fail("training.epochs", "training.epochs + finetune.epochs must be at least 1 (0 trains nothing and writes no model)");
  if (c.data.total_length % nn::downsampling(c.model.dance_enc) != 0)
    fail("data.total_length", "must be a multiple of DanceEnc's downsampling (" +
                                  std::to_string(nn::downsampling(c.model.dance_enc)) + "), got " +
                                  std::to_string(c.data.total_length));
  if (!(c.loss.rec_w >= 0) || !(c.loss.velo_w >= 0) || !std::isfinite(c.loss.rec_w + c.loss.velo_w) ||
      c.loss.rec_w + c.loss.velo_w <= 0)
    fail("loss.rec_w", "the loss weights must be finite, non-negative and not both zero");
  const bool aligned = nn::enhance_alignment(c.model) != nn::EnhanceAlignment::None;
  if (aligned && c.finetune.epochs > 0 && c.finetune.alignment_model.empty())
    fail("finetune.alignment_model", "fine-tuning needs the alignment network");
  if (!aligned && !c.finetune.alignment_model.empty())
    fail("finetune.alignment_model", "model.alignment none (W/O Alignment) uses no alignment network; leave it empty");
}

std::string training_kind_of_run_config(const std::filesystem::path& config_yaml) {
  const auto loads = [&](auto config, auto schema_of) {
    try {
      io::load_config(schema_of(config), config_yaml, {});
      return true;
    } catch (const Error&) {
      return false;
    }
  };
  const bool align = loads(AlignTrainingConfig{}, &align_training_schema);
  const bool enhance = loads(EnhanceTrainingConfig{}, &enhance_training_schema);
  if (align == enhance) return "";
  return align ? "align" : "enhance";
}

}  // namespace dancepro::train
