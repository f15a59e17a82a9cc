#include "dancepro/train/training_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = test::output_dir("training_config_" + name) / "config.yaml";
  std::ofstream(path) << text;
  return path;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return std::string(e.what());
  }
  return "no error";
}

TEST(TrainingConfig, DefaultsAreTheAuthorsSchedule) {
  AlignTrainingConfig a;
  EnhanceTrainingConfig e;
  EXPECT_EQ(a.training.epochs, 400);
  EXPECT_EQ(e.training.epochs, 100);
  EXPECT_EQ(e.finetune.epochs, 100);
  EXPECT_EQ(a.training.batch_size, 64);
  EXPECT_EQ(a.optimiser.lr, 1e-4);
  EXPECT_EQ(a.data.total_length, 3000);
  EXPECT_EQ(e.loss.velo_w, 1.0);
}

TEST(TrainingConfig, AnUnknownKeyIsReportedWithItsPathAndLine) {
  AlignTrainingConfig c;
  const auto path = write("unknown", "training:\n  epochs: 3\n  epoch: 4\n");
  EXPECT_EQ(message_of([&] { io::load_config(align_training_schema(c), path, {}); }),
            path.string() + ":3: unknown key 'training.epoch'");
  const std::vector<std::string> bad = {"optimizer.lr=1e-3"};
  EXPECT_NE(message_of([&] { io::load_config(align_training_schema(c), {}, bad); }).find("optimizer.lr"), std::string::npos);
}

TEST(TrainingConfig, ABadValueIsReportedWithItsPath) {
  AlignTrainingConfig c;
  const std::vector<std::string> zero_batch = {"training.batch_size=0"};
  io::load_config(align_training_schema(c), {}, zero_batch);
  EXPECT_EQ(message_of([&] { validate(c); }), "training.batch_size: must be in [1, 65536], got 0");
  EnhanceTrainingConfig e;
  const std::vector<std::string> odd = {"data.total_length=1001"};
  io::load_config(enhance_training_schema(e), {}, odd);
  EXPECT_NE(message_of([&] { validate(e); }).find("data.total_length: must be a multiple of"), std::string::npos);
  EnhanceTrainingConfig f;
  EXPECT_EQ(message_of([&] { validate(f); }), "finetune.alignment_model: fine-tuning needs the alignment network");
  const std::vector<std::string> model = {"model.transformer.heads=3"};
  AlignTrainingConfig m;
  io::load_config(align_training_schema(m), {}, model);
  EXPECT_NE(message_of([&] { validate(m); }).find("model.transformer.heads"), std::string::npos);
}

TEST(TrainingConfig, OutOfRangeValuesSayTheirRange) {
  const auto message = [](const std::vector<std::string>& overrides) {
    AlignTrainingConfig c;
    io::load_config(align_training_schema(c), {}, overrides);
    return message_of([&] { validate(c); });
  };
  EXPECT_EQ(message({"training.epochs=0"}), "training.epochs: must be in [1, 1000000], got 0");
  EXPECT_EQ(message({"training.epochs=2000000000"}), "training.epochs: must be in [1, 1000000], got 2000000000");
  EXPECT_EQ(message({"data.total_length=40"}), "data.total_length: must be in [56, 65536], got 40");
  EXPECT_EQ(message({"training.threads=-1"}), "training.threads: must be in [0, 4096], got -1");
  EXPECT_EQ(message({"optimiser.lr=.nan"}), "optimiser.lr: must be a positive finite number, got nan");
  EXPECT_EQ(message({"data.bucket_pool=0"}), "data.bucket_pool: must be in [1, 1000000], got 0");
  EnhanceTrainingConfig e;
  const std::vector<std::string> nothing = {"training.epochs=0", "finetune.epochs=0"};
  io::load_config(enhance_training_schema(e), {}, nothing);
  EXPECT_NE(message_of([&] { validate(e); }).find("must be at least 1 (0 trains nothing"), std::string::npos);
}

TEST(TrainingConfig, TheKindOfARunsConfigIsRecognised) {
  AlignTrainingConfig a;
  EnhanceTrainingConfig e;
  EXPECT_EQ(training_kind_of_run_config(write("kind_align", io::dump_config(align_training_schema(a), false))), "align");
  EXPECT_EQ(training_kind_of_run_config(write("kind_enhance", io::dump_config(enhance_training_schema(e), false))), "enhance");
  EXPECT_EQ(training_kind_of_run_config(write("kind_neither", "colour: blue\n")), "");
}

TEST(TrainingConfig, TheDumpedReferenceReadsBackAsTheSameConfig) {
  EnhanceTrainingConfig c;
  c.training.seed = 17;
  c.finetune.alignment_model = "runs/align/model.safetensors";
  const std::string text = io::dump_config(enhance_training_schema(c));
  EXPECT_NE(text.find("# "), std::string::npos);
  EnhanceTrainingConfig back;
  io::load_config(enhance_training_schema(back), write("dump", text), {});
  EXPECT_EQ(io::dump_config(enhance_training_schema(back), false), io::dump_config(enhance_training_schema(c), false));
}

}  // namespace
}  // namespace dancepro::train
