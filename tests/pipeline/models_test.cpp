// Loading the model folder: the shipped models, the wrong network, a newer version.
#include "dancepro/pipeline/models.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(Models, TheShippedModelsLoadWithTheirProvenance) {
  const Models models = load_models(default_model_dir(), true, true, c10::Device(c10::kCPU));
  ASSERT_TRUE(models.align && models.enhance);
  EXPECT_EQ(models.align_file.network, "align");
  EXPECT_EQ(models.enhance_file.network, "enhance");
  EXPECT_EQ(models.align_file.bytes, fs::file_size(default_model_dir() / "align.safetensors"));
  EXPECT_EQ(models.align_file.content_hash.rfind("fnv1a64:", 0), 0u);
  EXPECT_NE(models.enhance_file.training_run.find("docs/training.md"), std::string::npos);
  EXPECT_EQ(models.music_preset, "exact");
}

TEST(Models, OnlyTheNetworksAModeNeedsAreLoaded) {
  const Models models = load_models(default_model_dir(), true, false, c10::Device(c10::kCPU));
  EXPECT_TRUE(models.align);
  EXPECT_FALSE(models.enhance);
}

TEST(Models, AFileOfTheOtherNetworkIsRefusedByName) {
  const fs::path dir = test::output_dir("swapped");
  fs::copy_file(default_model_dir() / "enhance.safetensors", dir / "align.safetensors");
  try {
    load_models(dir, true, false, c10::Device(c10::kCPU));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "align.safetensors").string());
    EXPECT_NE(e.message().find("not a dancepro align network"), std::string::npos) << e.message();
  }
}

TEST(Models, AModelOfANewerDanceproIsRefused) {
  const fs::path dir = test::output_dir("newer");
  nn::TensorFile file = nn::read_tensor_file(default_model_dir() / "align.safetensors");
  file.metadata["dancepro.version"] = "9.0.0";
  nn::write_tensor_file(dir / "align.safetensors", file);
  EXPECT_THROW(load_models(dir, true, false, c10::Device(c10::kCPU)), Error);
  EXPECT_THROW(check_model_version("", "m.safetensors"), Error);
  EXPECT_THROW(check_model_version("0.1", "m.safetensors"), Error);
  EXPECT_NO_THROW(check_model_version("0.1.0", "m.safetensors"));
  EXPECT_THROW(check_model_version("0.99.0", "m.safetensors"), Error);
}

TEST(Models, AMissingFileSaysWhatAModelFolderHolds) {
  try {
    load_models(test::output_dir("empty"), false, true, c10::Device(c10::kCPU));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("align.safetensors and enhance.safetensors"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace dancepro::pipeline
