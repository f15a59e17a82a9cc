// train-enhance: trains the enhancement network (DanceEnc + warp + decoder, L1 + velocity loss)
// on the ground-truth alignment, then fine-tunes it on the alignment network's DTW paths
// (DESIGN §5.6), validated by the PoseError of its output.
//   train-enhance --config configs/enhance.yaml --run-dir runs/enhance [key=value ...]
//   train-enhance --resume runs/enhance [key=value ...]
//   train-enhance --dump-config
#include "dancepro/train/enhance_training.hpp"
#include "dancepro/train/training_config.hpp"
#include "training_tool.hpp"

int main(int argc, char** argv) {
  namespace train = dancepro::train;
  return train::run_training_tool<train::EnhanceTrainingConfig>(
      argc, argv, "enhance",
      "Train the enhancement network (DanceEnc + warp + decoder; L1 + velocity loss) on the "
      "ground-truth alignment, then fine-tune it on the alignment network's DTW paths (DESIGN 5.6).",
      &train::enhance_training_schema, &train::validate, &train::train_enhancement);
}
