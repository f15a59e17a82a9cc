#include "dancepro/nn/network_config.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

bool has_path(const io::ConfigSchema& schema, const std::string& path) {
  return std::any_of(schema.begin(), schema.end(), [&](const auto& f) { return f.path == path; });
}

std::string error_of(const auto& config) {
  try {
    validate(config);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The `model` section of a YAML document, emitted in a canonical form.
std::string model_section(const YAML::Node& root) {
  YAML::Emitter out;
  out << root["model"];
  return out.c_str();
}

TEST(NetworkConfig, NamesEverySizeUnderModel) {
  AlignNetConfig align;
  const io::ConfigSchema a = align_net_schema(align);
  for (const char* path : {"model.motion_enc.widths", "model.motion_enc.strides", "model.motion_enc.kernel",
                           "model.music_enc.norm", "model.music_enc.activation", "model.transformer.heads",
                           "model.transformer.feedforward", "model.transformer.dropout",
                           "model.attention.delta", "model.attention.band_symmetric", "model.use_convs"})
    EXPECT_TRUE(has_path(a, path)) << path;
  EnhanceNetConfig enhance;
  const io::ConfigSchema e = enhance_net_schema(enhance);
  for (const char* path : {"model.dance_enc.widths", "model.dance_enc.strides", "model.decoder.widths",
                           "model.decoder.scales", "model.attention.mask_value"})
    EXPECT_TRUE(has_path(e, path)) << path;
}

TEST(NetworkConfig, OverridesReachTheStruct) {
  AlignNetConfig config;
  const std::vector<std::string> overrides{"model.attention.delta=20", "model.motion_enc.widths=[64, 128]"};
  io::load_config(align_net_schema(config), {}, overrides);
  EXPECT_EQ(config.attention.delta, 20);
  EXPECT_EQ(config.motion_enc.widths, (std::vector<int>{64, 128}));
}

TEST(NetworkConfig, DefaultsAreValid) {
  EXPECT_EQ(error_of(AlignNetConfig{}), "");
  EXPECT_EQ(error_of(EnhanceNetConfig{}), "");
}

// The YAML spellings become enums once, at the config: the networks never compare strings.
TEST(NetworkConfig, StringOptionsParseToTheirEnums) {
  ConvStackConfig convs;
  convs.norm = "instance";
  convs.activation = "relu";
  EXPECT_EQ(conv_norm(convs), ConvNorm::Instance);
  EXPECT_EQ(conv_activation(convs), ConvActivation::Relu);
  convs.norm = "batch";
  convs.activation = "leaky_relu";
  EXPECT_EQ(conv_norm(convs), ConvNorm::Batch);
  EXPECT_EQ(conv_activation(convs), ConvActivation::LeakyRelu);
  TransformerConfig transformer;
  transformer.activation = "gelu";
  EXPECT_EQ(feedforward_activation(transformer), FeedForwardActivation::Gelu);
  EnhanceNetConfig enhance;
  enhance.alignment = "best_match";
  EXPECT_EQ(enhance_alignment(enhance), EnhanceAlignment::BestMatch);
}

// A config built in code (not through the schema's choices) with an unknown spelling is refused
// by validate, naming the field, instead of building a network without a norm.
TEST(NetworkConfig, RejectsAnUnknownNormOrActivation) {
  AlignNetConfig config;
  config.music_enc.norm = "group";
  EXPECT_EQ(error_of(config), "model.music_enc.norm: expected none, batch or instance, got 'group'");
  config = AlignNetConfig{};
  config.motion_enc.activation = "gelu";
  EXPECT_EQ(error_of(config), "model.motion_enc.activation: expected relu or leaky_relu, got 'gelu'");
  EnhanceNetConfig enhance;
  enhance.transformer.activation = "tanh";
  EXPECT_EQ(error_of(enhance), "model.transformer.activation: expected relu or gelu, got 'tanh'");
}

// The schema's allowed values are the enums' spellings, so a YAML file is refused with them.
TEST(NetworkConfig, TheSchemaOffersTheEnumsSpellings) {
  AlignNetConfig config;
  const io::ConfigSchema schema = align_net_schema(config);
  const auto field = std::find_if(schema.begin(), schema.end(), [](const auto& f) { return f.path == "model.motion_enc.norm"; });
  ASSERT_NE(field, schema.end());
  EXPECT_EQ(field->choices, (std::vector<std::string>{"none", "batch", "instance"}));
  const std::vector<std::string> overrides{"model.motion_enc.norm=group"};
  EXPECT_THROW(io::load_config(align_net_schema(config), {}, overrides), Error);
}

TEST(NetworkConfig, RejectsStridesThatDoNotMatchTheWidths) {
  AlignNetConfig config;
  config.motion_enc.strides = {1, 1};
  EXPECT_NE(error_of(config).find("model.motion_enc.strides: expected 3 values"), std::string::npos);
}

TEST(NetworkConfig, RejectsHeadsThatDoNotDivideTheWidth) {
  EnhanceNetConfig config;
  config.transformer.heads = 3;
  EXPECT_NE(error_of(config).find("model.transformer.heads"), std::string::npos);
}

TEST(NetworkConfig, RejectsADecoderThatDoesNotUndoTheDownsampling) {
  EnhanceNetConfig config;
  config.decoder.scales = {2, 2, 1};
  EXPECT_NE(error_of(config).find("model.decoder.scales"), std::string::npos);
}

TEST(NetworkConfig, RejectsAStridedAlignmentEncoder) {
  AlignNetConfig config;
  config.music_enc.strides = {1, 2, 1};
  EXPECT_NE(error_of(config).find("stride 1"), std::string::npos);
}

TEST(NetworkConfig, ShippedConfigsHoldTheDefaults) {
  // configs/align.yaml and configs/enhance.yaml carry the network sections as dump_config
  // writes them; other sections (data, optimiser) are the training module's.
  AlignNetConfig align;
  EnhanceNetConfig enhance;
  EXPECT_EQ(model_section(YAML::LoadFile((test::source_dir() / "configs/align.yaml").string())),
            model_section(YAML::Load(io::dump_config(align_net_schema(align), false))));
  EXPECT_EQ(model_section(YAML::LoadFile((test::source_dir() / "configs/enhance.yaml").string())),
            model_section(YAML::Load(io::dump_config(enhance_net_schema(enhance), false))));
}

}  // namespace
}  // namespace dancepro::nn
