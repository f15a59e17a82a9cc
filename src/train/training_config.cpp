#include "dancepro/train/training_config.hpp"

#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

void add_data(io::ConfigSchema& s, DataConfig& c) {
  s.emplace_back("data.train", &c.train, "training cache (make-cache), a safetensors file");
  s.emplace_back("data.val", &c.val, "validation cache");
  s.emplace_back("data.total_length", &c.total_length,
                 "frames per training pair: padded or cropped to this (the authors: 3000)");
  s.emplace_back("data.random_crop", &c.random_crop,
                 "crop longer pairs at a random offset per epoch (false: keep their start)");
  s.emplace_back("data.max_dances", &c.max_dances,
                 "train on at most this many professional dances, spread evenly (0: all)");
  s.emplace_back("data.max_copies", &c.max_copies,
                 "amateur copies per professional dance (0: all, the authors: 4)");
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
}

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw Error(path + ": " + message);
}

void validate_common(const DataConfig& d, const OptimiserConfig& o, const ScheduleConfig& s) {
  if (d.train.empty()) fail("data.train", "needs a cache file");
  if (d.total_length < 8) fail("data.total_length", "must be at least 8");
  if (d.max_dances < 0) fail("data.max_dances", "must not be negative");
  if (d.max_copies < 0) fail("data.max_copies", "must not be negative");
  if (d.max_val_copies < 0) fail("data.max_val_copies", "must not be negative");
  if (!(o.lr > 0)) fail("optimiser.lr", "must be positive");
  if (!(o.beta1 >= 0 && o.beta1 < 1)) fail("optimiser.beta1", "must be in [0, 1)");
  if (!(o.beta2 >= 0 && o.beta2 < 1)) fail("optimiser.beta2", "must be in [0, 1)");
  if (!(o.eps > 0)) fail("optimiser.eps", "must be positive");
  if (!(o.weight_decay >= 0)) fail("optimiser.weight_decay", "must not be negative");
  if (s.epochs < 0) fail("training.epochs", "must not be negative");
  if (s.batch_size < 1) fail("training.batch_size", "must be at least 1");
  if (s.validate_every < 0) fail("training.validate_every", "must not be negative");
  if (!(s.checkpoint_every_s > 0)) fail("training.checkpoint_every_s", "must be positive");
  if (!(s.time_limit_s >= 0)) fail("training.time_limit_s", "must not be negative");
  if (s.stop_after_steps < 0) fail("training.stop_after_steps", "must not be negative");
  if (s.threads < 0) fail("training.threads", "must not be negative");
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
  return s;
}

void validate(const AlignTrainingConfig& c) {
  nn::validate(c.model);
  validate_common(c.data, c.optimiser, c.training);
  if (c.data.total_length < 56) fail("data.total_length", "the alignment network needs at least 56 frames");
  if (!(c.loss.corr_w > 0)) fail("loss.corr_w", "must be positive");
  if (!(c.loss.margin >= 0)) fail("loss.margin", "must not be negative");
}

void validate(const EnhanceTrainingConfig& c) {
  nn::validate(c.model);
  validate_common(c.data, c.optimiser, c.training);
  if (c.data.total_length % nn::downsampling(c.model.dance_enc) != 0)
    fail("data.total_length", "must be a multiple of DanceEnc's downsampling (" +
                                  std::to_string(nn::downsampling(c.model.dance_enc)) + ")");
  if (!(c.loss.rec_w >= 0) || !(c.loss.velo_w >= 0) || c.loss.rec_w + c.loss.velo_w <= 0)
    fail("loss.rec_w", "the loss weights must be non-negative and not both zero");
  if (c.finetune.epochs < 0) fail("finetune.epochs", "must not be negative");
  if (c.finetune.epochs > 0 && c.finetune.alignment_model.empty())
    fail("finetune.alignment_model", "fine-tuning needs the alignment network");
}

}  // namespace dancepro::train
