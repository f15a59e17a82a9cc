// The sizes of the two networks as plain structs, each described by an io::ConfigSchema under
// `model.` (e.g. `model.motion_enc.widths`, `model.attention.delta`). The defaults are the
// authors' (DESIGN §5.4 tables, §5.6 hyper-parameters), so a default-constructed config builds
// the networks of the paper with exactly their parameter counts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dancepro/io/choices.hpp"
#include "dancepro/io/config.hpp"

namespace dancepro::nn {

// The string options of the configs keep their YAML spellings (what a config file and a model
// file's stored config say); the networks take them as these enums, parsed once by the functions
// below, which validate() calls. Each table (io/choices.hpp) is the one list of a choice's
// spellings: the schema's allowed values and the parser both come from it.

enum class ConvNorm { None, Batch, Instance };
inline constexpr std::array<io::Choice<ConvNorm>, 3> kConvNorms = {
    {{"none", ConvNorm::None}, {"batch", ConvNorm::Batch}, {"instance", ConvNorm::Instance}}};

enum class ConvActivation { Relu, LeakyRelu };
inline constexpr std::array<io::Choice<ConvActivation>, 2> kConvActivations = {
    {{"relu", ConvActivation::Relu}, {"leaky_relu", ConvActivation::LeakyRelu}}};

enum class FeedForwardActivation { Relu, Gelu };
inline constexpr std::array<io::Choice<FeedForwardActivation>, 2> kFeedForwardActivations = {
    {{"relu", FeedForwardActivation::Relu}, {"gelu", FeedForwardActivation::Gelu}}};

// A stack of conv blocks (DESIGN §5.4 "Common conv block"): ReflectionPad1d((k−1)/2, k/2) →
// Conv1d(kernel k, stride, bias) → norm → activation, one block per entry of `widths`.
struct ConvStackConfig {
  int in_channels = 0;             // channels of the input features
  std::vector<int> widths;         // output channels of each block; the last is the model width d
  std::vector<int> strides;        // one per block; a stride-s block maps L frames to ⌈L/s⌉
  int kernel = 32;
  std::string norm = "none";              // none | batch | instance (affine); the authors: none (ConvNorm)
  std::string activation = "leaky_relu";  // relu | leaky_relu (ConvActivation)
  double leaky_slope = 0.2;               // negative slope of leaky_relu
};

// The band that limits self-attention (DESIGN §5.4 "Band mask").
struct AttentionConfig {
  int delta = 50;              // the authors' `pad`
  double mask_value = -1e5;    // additive score outside the band (the authors' finite "−∞")
  bool band_symmetric = false; // false: j − i ∈ [−δ, δ−1] (the code); true: |i − j| < δ (Eq. 4)
};

// A stack of post-norm Transformer encoder layers (PyTorch 1.6, DESIGN §5.4), no positional
// encoding. The model width d is the last conv width.
struct TransformerConfig {
  int layers = 2;
  int heads = 4;
  int feedforward = 128;            // hidden width of the feed-forward block
  double dropout = 0.5;             // on attention probabilities, the sublayer outputs and the FF
  std::string activation = "relu";  // relu | gelu, inside the feed-forward block (FeedForwardActivation)
};

// The alignment network (DESIGN §5.4 "Alignment network"): MotionEnc on the 126 motion
// features, MusicEnc on the 80 mel bands, each convs → transformer, own weights, same
// transformer sizes and band.
struct AlignNetConfig {
  ConvStackConfig motion_enc{126, {126, 128, 128}, {1, 1, 1}};
  ConvStackConfig music_enc{80, {80, 128, 128}, {1, 1, 1}};
  TransformerConfig transformer;
  AttentionConfig attention;
  // The authors' ablation switches (isConv / isTrans): without convs, a per-frame
  // Linear(in → d) + the conv activation replaces them; without transformer, the convs alone.
  bool use_convs = true;
  bool use_transformer = true;
};

// The upsampling decoder of the enhancement network: per layer, linear upsampling by `scales[l]`
// (align_corners = false), then a per-frame Linear to `widths[l]`, ReLU on all but the last.
struct DecoderConfig {
  std::vector<int> widths{128, 64, 60};  // the last is the number of output channels
  std::vector<int> scales{2, 2, 2};      // their product must equal the encoder's downsampling
};

// Which alignment the enhancement network is trained and run with (`model.alignment`; the
// paper's Table 2). The full model warps by the alignment network's DTW path.
enum class EnhanceAlignment {
  Dtw,        // "dtw": the DTW path (fine-tuning and the pipeline), the ground truth before it
  BestMatch,  // "best_match", the paper's W/O DTW: per music frame the amateur frame of least
              // affinity distance (align::best_row_per_column), no path
  None,       // "none", the paper's W/O Alignment: the identity, in training and at inference
};

// The enhancement network (DESIGN §5.4 "Enhancement network"): DanceEnc (strided convs →
// transformer at latent resolution), the warp by the pooled alignment matrix, the decoder.
struct EnhanceNetConfig {
  ConvStackConfig dance_enc{60, {64, 128, 256}, {2, 2, 2}, 32, "none", "relu"};
  TransformerConfig transformer{2, 4, 256, 0.1};
  AttentionConfig attention;
  DecoderConfig decoder;
  // The paper's DanceEnc ablations (Table 2), as the alignment network's switches: without
  // convs ("Transformer only"), a per-frame Linear(in → d) + the conv activation, then an
  // average over each run of downsampling() frames (so the latent rate, the warp and the decoder
  // stay as they are); without transformer ("ConvNet only"), the convs alone.
  bool use_convs = true;
  bool use_transformer = true;
  std::string alignment = "dtw";  // dtw | best_match | none (EnhanceAlignment)
  // Ours, not the authors' (docs/training.md §5): the decoder predicts a correction added to the
  // amateur directions warped into music time at the frame rate, instead of the whole output. The
  // authors' decoder rebuilds every frame from the 1/8-rate latent, which smooths what it does not
  // need to change (a professional dance with its own song moves PoseError 2.16 by the spatial
  // stage alone); the residual one starts as the warp itself (its last layer zero).
  bool residual = false;
};
inline constexpr std::array<io::Choice<EnhanceAlignment>, 3> kEnhanceAlignments = {
    {{"dtw", EnhanceAlignment::Dtw}, {"best_match", EnhanceAlignment::BestMatch}, {"none", EnhanceAlignment::None}}};

// The string options as their enums. Each throws dancepro::Error naming the field and the
// allowed spellings ("model.alignment: expected dtw, best_match or none, got 'x'") for another
// value; `prefix` is the stack's path ("model.motion_enc").
EnhanceAlignment enhance_alignment(const EnhanceNetConfig& config);
ConvNorm conv_norm(const ConvStackConfig& convs, const std::string& prefix = "convs");
ConvActivation conv_activation(const ConvStackConfig& convs, const std::string& prefix = "convs");
FeedForwardActivation feedforward_activation(const TransformerConfig& transformer);

// Schemas whose targets are the members of `config` (which must outlive the schema); the
// members' current values are the defaults that dump_config prints.
io::ConfigSchema align_net_schema(AlignNetConfig& config);
io::ConfigSchema enhance_net_schema(EnhanceNetConfig& config);

// Throw dancepro::Error naming the offending path (e.g. "model.motion_enc.strides: expected 3
// values, one per width") for sizes that cannot build a network.
void validate(const AlignNetConfig& config);
void validate(const EnhanceNetConfig& config);

// Product of a stack's strides: how many input frames make one latent frame.
int downsampling(const ConvStackConfig& convs);

}  // namespace dancepro::nn
