// The configs of the two training tools (DESIGN §5.6), each one plain struct whose defaults are
// the authors' schedule, and the io::ConfigSchema that reads it from YAML with `key=value`
// overrides. The `model.` part is the nn module's (network_config.hpp); this file adds `data.`,
// `optimiser.`, `training.`, `loss.` and, for the enhancement, `finetune.`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "dancepro/io/config.hpp"
#include "dancepro/nn/network_config.hpp"

namespace dancepro::train {

struct DataConfig {
  std::string train = ".device/cache/train.safetensors";  // training cache (make-cache)
  std::string val = ".device/cache/val.safetensors";      // validation cache
  int total_length = 3000;  // T̄: training pairs are padded or cropped to this many frames
  bool random_crop = true;  // a longer pair is cropped at a random offset (else at its start)
  // padded: the authors' batches, every one padded to total_length; bucketed: the same epochs
  // in batches of similar lengths, each padded only as far as its longest pair needs — the loss
  // is still the authors' loss at total_length (data/batch.hpp, train/layout_losses.hpp).
  std::string layout = "bucketed";
  int bucket_pool = 16;     // bucketed: batches per length-sorted pool
  int max_dances = 0;       // train on at most this many professional dances, spread evenly (0: all)
  int max_copies = 0;       // and at most this many amateur copies of each (0: all)
  // Ours: also train on each professional dance as its own copy (data::add_professional_copies).
  bool professional_copies = false;
  int max_val_copies = 0;   // validate on at most this many val copies, spread evenly (0: all)
};

// Adam (DESIGN §5.6: lr 1e-4, betas (0.9, 0.999), eps 1e-8, no weight decay, no schedule).
struct OptimiserConfig {
  double lr = 1e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0.0;
};

struct ScheduleConfig {
  int epochs = 400;            // the authors: 400 alignment epochs, 100 (+100) enhancement
  int batch_size = 64;
  std::int64_t seed = 0;       // weights, data order, crops, dropout, triplet negatives
  int validate_every = 20;     // epochs between validations (the authors' store_freq); 0: at the end
  double checkpoint_every_s = 600;  // seconds between `last` checkpoints within an epoch
  double time_limit_s = 0;     // stop cleanly, with a checkpoint, after this long (0: no limit)
  std::int64_t stop_after_steps = 0;  // the same after this many steps of this process (0: none)
  std::string device = "cpu";  // cpu | cuda | cuda:N
  int threads = 0;             // LibTorch intra-op threads (0: all cores)
  bool bf16 = true;            // bf16 autocast of the forward pass on CUDA (never on the CPU)
  // A model file of this tool's network (a run's model.safetensors or an export-model file)
  // whose weights start a new run instead of the random init: continuing on a fresh machine
  // where a checkpoint cannot travel (Adam starts afresh). Not used when resuming a checkpoint.
  std::string init_model;
  // Data-parallel runs (distributed.hpp): how long a rank waits for the others in one
  // collective — the rendezvous, a step's sums, rank 0's validation and checkpoints at the end
  // of an epoch — before it fails saying another rank died or hung.
  double dist_timeout_s = 1800;
};

// DESIGN §5.6 "Alignment loss": corr_w · triplet(margin, ε).
struct AlignLossConfig {
  double corr_w = 1.0;
  double margin = 1.0;
  double eps = 1e-6;
};

// DESIGN §5.6: rec_w · L_rec + velo_w · L_vel (velo_w 1 as in the authors' README).
struct EnhanceLossConfig {
  double rec_w = 1.0;
  double velo_w = 1.0;
};

// DESIGN §5.6 schedule step 4: after `training.epochs` on the ground-truth alignment, continue
// (optimiser state kept) on the alignment network's DTW paths.
struct FinetuneConfig {
  int epochs = 100;               // 0: no fine-tuning
  std::string alignment_model;    // the alignment network (train-align's model.safetensors)
  std::string dtw = "auto";       // auto | cpu | cuda: where the DTW paths are computed
  // Another run's finetune_paths.safetensors of the same alignment network, used instead of
  // computing the train copies' paths again when it holds this set's copies and method (the
  // ablations share the full model's paths).
  std::string paths_file;
};

struct AlignTrainingConfig {
  nn::AlignNetConfig model;
  AlignLossConfig loss;
  DataConfig data;
  OptimiserConfig optimiser;
  ScheduleConfig training;
};

struct EnhanceTrainingConfig {
  nn::EnhanceNetConfig model;
  EnhanceLossConfig loss;
  DataConfig data;
  OptimiserConfig optimiser;
  ScheduleConfig training = [] {
    ScheduleConfig s;
    s.epochs = 100;  // the authors' README: 100 epochs on the ground truth, then 100 fine-tuning
    return s;
  }();
  FinetuneConfig finetune;
};

// Which training tool's config a run directory's config.yaml holds: "align", "enhance", or ""
// when it is neither (it loads with one schema, not the other), for --resume to name a mismatch.
std::string training_kind_of_run_config(const std::filesystem::path& config_yaml);

// The schemas (targets are `config`'s members, which must outlive the schema).
io::ConfigSchema align_training_schema(AlignTrainingConfig& config);
io::ConfigSchema enhance_training_schema(EnhanceTrainingConfig& config);

// Throw dancepro::Error naming the offending key and the range it must lie in (e.g.
// "training.batch_size: must be in [1, 65536], got 0") for values no run can use; the model part
// is checked by nn::validate.
void validate(const AlignTrainingConfig& config);
void validate(const EnhanceTrainingConfig& config);

}  // namespace dancepro::train
