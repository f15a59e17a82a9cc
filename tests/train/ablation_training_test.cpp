// The paper's ablations (Table 2) are trained by the same tool as the full model, switched in
// the model config: each variant trains a few steps on a tiny set, fine-tunes on what it warps
// by, is validated through that warp, and its model file says which variant it is.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/model_file.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "dancepro/train/align_training.hpp"
#include "dancepro/train/enhance_training.hpp"
#include "dancepro/train/metrics_log.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

struct Ablation {
  const char* name;
  const char* alignment;
  bool use_convs, use_transformer;
  const char* pipeline_metric;  // the first validation value: the one that picks the model
};
constexpr Ablation kAblations[] = {
    {"full", "dtw", true, true, "val_pose_error_dtw"},
    {"wo_dtw", "best_match", true, true, "val_pose_error_best_match"},
    {"wo_alignment", "none", true, true, "val_pose_error_identity"},
    {"convnet_only", "dtw", true, false, "val_pose_error_dtw"},
    {"transformer_only", "dtw", false, true, "val_pose_error_dtw"},
};

// One tiny alignment network for all variants.
const std::filesystem::path& ablation_inputs() {
  static const std::filesystem::path dir = [] {
    const auto d = test::output_dir("ablation_inputs");
    AlignTrainingConfig align = tiny::align_config(tiny::write_cache(d, {128, 96}, 2, 21), 1);
    const RunStart start = tiny::new_run(align_training_schema(align), d / "align");
    train_alignment(align, start.config_yaml, start.run, false);
    return d;
  }();
  return dir;
}

TEST(AblationTraining, EachVariantTrainsFineTunesAndSaysWhatItIs) {
  const auto& inputs = ablation_inputs();
  for (const Ablation& a : kAblations) {
    EnhanceTrainingConfig config = tiny::enhance_config(inputs / "tiny.safetensors", 1);
    config.model.alignment = a.alignment;
    config.model.use_convs = a.use_convs;
    config.model.use_transformer = a.use_transformer;
    config.finetune.epochs = 1;
    if (std::string(a.alignment) != "none") config.finetune.alignment_model = (inputs / "align" / "model.safetensors").string();
    const auto dir = test::output_dir(std::string("ablation_") + a.name);
    const RunStart start = tiny::new_run(enhance_training_schema(config), dir / "run");
    ASSERT_EQ(train_enhancement(config, start.config_yaml, start.run, false), LoopEnd::Finished) << a.name;

    MetricsLog log(start.run.metrics());
    log.resume(100);
    ASSERT_EQ(log.rows().size(), 2u) << a.name;
    EXPECT_EQ(log.rows()[1].stage, "finetune") << a.name;
    const auto& last = log.rows()[1].values;
    const auto first_val = std::find_if(last.begin(), last.end(), [](const auto& v) { return v.first.rfind("val_", 0) == 0; });
    ASSERT_NE(first_val, last.end()) << a.name;
    EXPECT_EQ(first_val->first, a.pipeline_metric) << a.name;

    const nn::LoadedEnhanceNet loaded = nn::load_enhance_net(start.run.model(), c10::Device(c10::kCPU));
    EXPECT_EQ(loaded.config.alignment, a.alignment) << a.name;
    EXPECT_EQ(loaded.config.use_convs, a.use_convs) << a.name;
    EXPECT_EQ(loaded.config.use_transformer, a.use_transformer) << a.name;
    const auto cells = start.run.root / "finetune_paths.safetensors";
    if (std::string(a.alignment) == "none") {
      EXPECT_FALSE(std::filesystem::exists(cells)) << a.name;  // no alignment network: the identity
    } else {
      ASSERT_TRUE(std::filesystem::exists(cells)) << a.name;
      EXPECT_EQ(nn::read_tensor_file(cells).metadata.at("method"), a.alignment) << a.name;
    }
  }
}

TEST(AblationTraining, WithoutAlignmentTakesNoAlignmentNetwork) {
  EnhanceTrainingConfig config = tiny::enhance_config(ablation_inputs() / "tiny.safetensors", 1);
  config.model.alignment = "none";
  config.finetune.alignment_model = (ablation_inputs() / "align" / "model.safetensors").string();
  EXPECT_THROW(validate(config), Error);
  config.finetune.alignment_model.clear();
  EXPECT_NO_THROW(validate(config));
  config.finetune.epochs = 1;
  EXPECT_NO_THROW(validate(config));  // W/O Alignment fine-tunes on the identity
  config.model.alignment = "best_match";
  EXPECT_THROW(validate(config), Error);  // it fine-tunes on the alignment network's matches
}

}  // namespace
}  // namespace dancepro::train
