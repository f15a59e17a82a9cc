// train-align: trains the alignment network (MotionEnc + MusicEnc, triplet loss; DESIGN §5.6)
// from a training cache (make-cache), validated by the TimeError of its DTW paths.
//   train-align --config configs/align.yaml --run-dir runs/align [key=value ...]
//   train-align --resume runs/align [key=value ...]
//   train-align --dump-config
#include "dancepro/train/align_training.hpp"
#include "dancepro/train/training_config.hpp"
#include "training_tool.hpp"

int main(int argc, char** argv) {
  namespace train = dancepro::train;
  return train::run_training_tool<train::AlignTrainingConfig>(
      argc, argv, "align", "Train the alignment network (MotionEnc + MusicEnc, triplet loss; DESIGN 5.6).",
      &train::align_training_schema, &train::validate, &train::train_alignment);
}
