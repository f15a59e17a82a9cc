// train-enhance: the enhancement network (DanceEnc → warp → decoder) trained on the ground-truth
// alignment with the L1 and velocity losses, then fine-tuned — optimiser state kept — on the
// alignment network's column-normalised DTW paths (DESIGN §5.6 schedule steps 2–4). Validated by
// the PoseError of its output on the validation copies, warped by the ground truth and, when
// the alignment network is given, by its DTW paths (the whole pipeline).
#pragma once

#include "dancepro/train/distributed.hpp"
#include "dancepro/train/epoch_loop.hpp"
#include "dancepro/train/run_directory.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

// Trains `config` in `run` (from the start, or with `resume` from its last checkpoint). The
// fine-tuning stage computes the train copies' DTW paths once and keeps them in the run
// directory (finetune_paths.safetensors). The run's model.safetensors is the network of its best
// validation PoseError — through the DTW paths when finetune.alignment_model is set, else
// through the ground truth. With `communicator`, this process is one rank of a data-parallel
// run (distributed.hpp, epoch_loop.hpp).
LoopEnd train_enhancement(const EnhanceTrainingConfig& config, const std::string& config_yaml,
                          const RunDirectory& run, bool resume, Communicator* communicator = nullptr);

}  // namespace dancepro::train
