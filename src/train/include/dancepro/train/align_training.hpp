// train-align: the alignment network (MotionEnc + MusicEnc) trained with the triplet loss on the
// ground-truth alignment of the amateur copies (DESIGN §5.6 "Alignment loss", schedule step 1),
// validated by the TimeError of its DTW paths on the validation copies.
#pragma once

#include "dancepro/train/distributed.hpp"
#include "dancepro/train/epoch_loop.hpp"
#include "dancepro/train/run_directory.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

// Trains `config` in `run` — from the start, or, with `resume`, from run.last_checkpoint() (when
// there is one). The run's model.safetensors is the network of its best validation TimeError.
// `config_yaml` is what checkpoints store (the run's config.yaml). With `communicator`, this
// process is one rank of a data-parallel run (distributed.hpp, epoch_loop.hpp).
LoopEnd train_alignment(const AlignTrainingConfig& config, const std::string& config_yaml,
                        const RunDirectory& run, bool resume, Communicator* communicator = nullptr);

}  // namespace dancepro::train
