#include "dancepro/nn/network_config.hpp"

#include <functional>
#include <numeric>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw Error(path + ": " + message);
}

void add_conv_stack(io::ConfigSchema& schema, const std::string& prefix, ConvStackConfig& c,
                    const std::string& what) {
  schema.emplace_back(prefix + ".in_channels", &c.in_channels,
                      "input channels (" + what + "); must match the features");
  schema.emplace_back(prefix + ".widths", &c.widths, "output channels of each conv block");
  schema.emplace_back(prefix + ".strides", &c.strides, "stride of each conv block");
  schema.emplace_back(prefix + ".kernel", &c.kernel,
                      "conv kernel size (reflection padding (k-1)/2 left, k/2 right)");
  schema.emplace_back(prefix + ".norm", &c.norm, "norm after each conv",
                      io::choice_names(kConvNorms));
  schema.emplace_back(prefix + ".activation", &c.activation, "activation after each conv",
                      io::choice_names(kConvActivations));
  schema.emplace_back(prefix + ".leaky_slope", &c.leaky_slope, "negative slope of leaky_relu");
}

void add_transformer(io::ConfigSchema& schema, TransformerConfig& c) {
  schema.emplace_back("model.transformer.layers", &c.layers, "post-norm encoder layers");
  schema.emplace_back("model.transformer.heads", &c.heads, "attention heads (must divide d)");
  schema.emplace_back("model.transformer.feedforward", &c.feedforward,
                      "hidden width of the feed-forward block");
  schema.emplace_back("model.transformer.dropout", &c.dropout,
                      "dropout on attention probabilities, sublayer outputs and feed-forward");
  schema.emplace_back("model.transformer.activation", &c.activation,
                      "feed-forward activation", io::choice_names(kFeedForwardActivations));
}

void add_attention(io::ConfigSchema& schema, AttentionConfig& c) {
  schema.emplace_back("model.attention.delta", &c.delta,
                      "band half-width in frames at full resolution");
  schema.emplace_back("model.attention.mask_value", &c.mask_value,
                      "additive score outside the band (the authors' -1e5)");
  schema.emplace_back("model.attention.band_symmetric", &c.band_symmetric,
                      "true: |i-j| < delta (the paper); false: j-i in [-delta, delta-1] (the code)");
}

void check_positive(const std::vector<int>& values, const std::string& path) {
  for (int v : values)
    if (v <= 0) fail(path, "every entry must be positive, got " + std::to_string(v));
}

void validate_convs(const ConvStackConfig& c, const std::string& prefix) {
  if (c.in_channels <= 0) fail(prefix + ".in_channels", "must be positive");
  if (c.widths.empty()) fail(prefix + ".widths", "needs at least one conv block");
  check_positive(c.widths, prefix + ".widths");
  if (c.strides.size() != c.widths.size())
    fail(prefix + ".strides",
         "expected " + std::to_string(c.widths.size()) + " values, one per width");
  check_positive(c.strides, prefix + ".strides");
  if (c.kernel <= 0) fail(prefix + ".kernel", "must be positive");
  conv_norm(c, prefix);
  conv_activation(c, prefix);
}

void validate_transformer(const TransformerConfig& c, int d_model) {
  if (c.layers < 0) fail("model.transformer.layers", "must not be negative");
  if (c.heads <= 0 || d_model % c.heads != 0)
    fail("model.transformer.heads", "must divide the model width " + std::to_string(d_model));
  if (c.feedforward <= 0) fail("model.transformer.feedforward", "must be positive");
  if (c.dropout < 0.0 || c.dropout >= 1.0) fail("model.transformer.dropout", "must be in [0, 1)");
  feedforward_activation(c);
}

void validate_attention(const AttentionConfig& c) {
  if (c.delta < 1) fail("model.attention.delta", "must be at least 1");
  if (!(c.mask_value < 0.0)) fail("model.attention.mask_value", "must be negative");
}

}  // namespace

int downsampling(const ConvStackConfig& convs) {
  return std::accumulate(convs.strides.begin(), convs.strides.end(), 1, std::multiplies<>());
}

io::ConfigSchema align_net_schema(AlignNetConfig& config) {
  io::ConfigSchema schema;
  add_conv_stack(schema, "model.motion_enc", config.motion_enc, "126 motion features");
  add_conv_stack(schema, "model.music_enc", config.music_enc, "80 mel bands");
  add_transformer(schema, config.transformer);
  add_attention(schema, config.attention);
  schema.emplace_back("model.use_convs", &config.use_convs,
                      "false: a per-frame Linear replaces the convs (the authors' isTrans alone)");
  schema.emplace_back("model.use_transformer", &config.use_transformer,
                      "false: the convs alone (the authors' isConv alone)");
  return schema;
}

io::ConfigSchema enhance_net_schema(EnhanceNetConfig& config) {
  io::ConfigSchema schema;
  add_conv_stack(schema, "model.dance_enc", config.dance_enc, "60 bone-direction channels");
  add_transformer(schema, config.transformer);
  add_attention(schema, config.attention);
  schema.emplace_back("model.decoder.widths", &config.decoder.widths,
                      "output channels of each decoder layer; the last is the output");
  schema.emplace_back("model.decoder.scales", &config.decoder.scales,
                      "linear upsampling factor before each decoder layer");
  schema.emplace_back("model.use_convs", &config.use_convs,
                      "false: a per-frame Linear and frame averaging replace DanceEnc's convs "
                      "(the paper's Transformer-only DanceEnc)");
  schema.emplace_back("model.use_transformer", &config.use_transformer,
                      "false: DanceEnc's convs alone (the paper's ConvNet-only DanceEnc)");
  schema.emplace_back("model.alignment", &config.alignment,
                      "the warp it is trained and run with: dtw (the paper's model), best_match "
                      "(W/O DTW) or none (W/O Alignment: the identity)",
                      io::choice_names(kEnhanceAlignments));
  schema.emplace_back("model.residual", &config.residual,
                      "true: the decoder's output is added to the amateur directions warped into music "
                      "time (ours, not the authors'; it starts as the warp)");
  return schema;
}

void validate(const AlignNetConfig& config) {
  validate_convs(config.motion_enc, "model.motion_enc");
  validate_convs(config.music_enc, "model.music_enc");
  if (config.motion_enc.widths.back() != config.music_enc.widths.back())
    fail("model.music_enc.widths", "the last width must equal model.motion_enc's (" +
                                       std::to_string(config.motion_enc.widths.back()) +
                                       "): the affinity compares the two latents");
  if (downsampling(config.motion_enc) != 1 || downsampling(config.music_enc) != 1)
    fail("model.motion_enc.strides", "the alignment encoders must keep the frame rate (stride 1)");
  if (!config.use_convs && !config.use_transformer)
    fail("model.use_convs", "at least one of use_convs and use_transformer must be true");
  validate_transformer(config.transformer, config.motion_enc.widths.back());
  validate_attention(config.attention);
}

EnhanceAlignment enhance_alignment(const EnhanceNetConfig& config) {
  return io::parse_choice(kEnhanceAlignments, config.alignment, "model.alignment");
}

ConvNorm conv_norm(const ConvStackConfig& convs, const std::string& prefix) {
  return io::parse_choice(kConvNorms, convs.norm, prefix + ".norm");
}

ConvActivation conv_activation(const ConvStackConfig& convs, const std::string& prefix) {
  return io::parse_choice(kConvActivations, convs.activation, prefix + ".activation");
}

FeedForwardActivation feedforward_activation(const TransformerConfig& transformer) {
  return io::parse_choice(kFeedForwardActivations, transformer.activation, "model.transformer.activation");
}

void validate(const EnhanceNetConfig& config) {
  validate_convs(config.dance_enc, "model.dance_enc");
  if (!config.use_convs && !config.use_transformer)
    fail("model.use_convs", "at least one of use_convs and use_transformer must be true");
  enhance_alignment(config);
  validate_transformer(config.transformer, config.dance_enc.widths.back());
  validate_attention(config.attention);
  const DecoderConfig& d = config.decoder;
  if (d.widths.empty()) fail("model.decoder.widths", "needs at least one layer");
  check_positive(d.widths, "model.decoder.widths");
  if (d.scales.size() != d.widths.size())
    fail("model.decoder.scales",
         "expected " + std::to_string(d.widths.size()) + " values, one per width");
  check_positive(d.scales, "model.decoder.scales");
  const int up = std::accumulate(d.scales.begin(), d.scales.end(), 1, std::multiplies<>());
  if (up != downsampling(config.dance_enc))
    fail("model.decoder.scales", "their product " + std::to_string(up) +
                                     " must equal the product of model.dance_enc.strides (" +
                                     std::to_string(downsampling(config.dance_enc)) + ")");
  if (d.widths.back() != config.dance_enc.in_channels)
    fail("model.decoder.widths", "the last width must equal model.dance_enc.in_channels (" +
                                     std::to_string(config.dance_enc.in_channels) + ")");
}

}  // namespace dancepro::nn
