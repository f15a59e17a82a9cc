#include "dancepro/nn/encoder.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "authors_reference.hpp"
#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::nn {
namespace {

ConvStackConfig small_convs(std::vector<int> strides = {2, 2, 2}) {
  return ConvStackConfig{12, {8, 16, 16}, std::move(strides), 8, "none", "relu"};
}
const TransformerConfig kSmallTransformer{2, 2, 16, 0.1};

TEST(PaddingMask, MarksFramesFromEachLength) {
  const torch::Tensor mask = padding_mask(torch::tensor({3, 5}), 5);
  EXPECT_TRUE(torch::equal(mask, torch::tensor({0, 0, 0, 1, 1, 0, 0, 0, 0, 0}).view({2, 5}).to(torch::kBool)));
}

TEST(ConvBlock, StrideTwoMapsLengthToItsHalfRoundedUp) {
  ConvBlock block(12, 8, 2, small_convs());
  EXPECT_EQ(block(torch::randn({1, 12, 101})).size(2), 51);
  EXPECT_EQ(block(torch::randn({1, 12, 100})).size(2), 50);
}

TEST(ConvBlock, PadsByReflectionAndActivates) {
  ConvStackConfig config = small_convs();
  config.activation = "leaky_relu";
  ConvBlock block(12, 8, 1, config);
  const torch::Tensor x = torch::randn({2, 12, 40});
  // Kernel 8: 3 reflected frames on the left, 4 on the right, as ReflectionPad1d((k−1)/2, k/2).
  const torch::Tensor padded =
      torch::cat({x.slice(2, 1, 4).flip(2), x, x.slice(2, 35, 39).flip(2)}, 2);
  const torch::Tensor expected =
      torch::leaky_relu(torch::conv1d(padded, block->conv->weight, block->conv->bias), 0.2);
  // Tolerance: each output sums 12 · 8 products and the bias; Σ|terms| from the absolute values
  // of the same convolution, for two evaluations that may differ in order.
  const double terms = torch::conv1d(padded.abs(), block->conv->weight.abs(), block->conv->bias.abs())
                           .max()
                           .item<double>();
  EXPECT_LT((block(x) - expected).abs().max().item<double>(), test::reordering_bound(terms, {12 * 8 + 1}));
}

TEST(ConvBlock, InstanceNormAddsAnAffinePair) {
  ConvStackConfig config = small_convs();
  config.norm = "instance";
  EXPECT_EQ(testing::parameter_count(*ConvBlock(12, 8, 1, config)), 12 * 8 * 8 + 8 + 2 * 8);
}

TEST(Encoder, SubsamplesThePaddingMaskAtEveryStride) {
  Encoder encoder(small_convs(), kSmallTransformer, AttentionConfig{}, true, true, PaddedOutput::Kept);
  const torch::Tensor latent = encoder->latent_padding(testing::padding_from_lengths({100}, 160));
  ASSERT_EQ(latent.size(1), 20);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(latent[0][i].item<bool>(), 8 * i >= 100) << i;
}

TEST(Encoder, ZeroedOutputIsZeroOnPaddedFramesOnly) {
  Encoder encoder(small_convs({1, 1, 1}), kSmallTransformer, AttentionConfig{}, true, true,
                  PaddedOutput::Zeroed);
  const torch::Tensor out = encoder(torch::randn({1, 12, 96}), testing::padding_from_lengths({60}, 96));
  EXPECT_EQ(out.slice(2, 60, 96).abs().max().item<double>(), 0.0);
  EXPECT_GT(out.slice(2, 0, 60).abs().min().item<double>(), 0.0);
}

TEST(Encoder, WithoutConvsUsesAPerFrameLinear) {
  Encoder encoder(small_convs({1, 1, 1}), kSmallTransformer, AttentionConfig{}, /*use_convs=*/false, true,
                  PaddedOutput::Zeroed);
  EXPECT_EQ(encoder->downsampling(), 1);
  EXPECT_EQ(testing::parameter_count(*encoder, "linear."), 12 * 16 + 16);
  EXPECT_EQ(encoder(torch::randn({2, 12, 50}), torch::Tensor()).sizes(), (std::vector<std::int64_t>{2, 16, 50}));
}

// Without convs a strided stack keeps its latent rate: the per-frame Linear is averaged over
// each run of Π strides frames (the Transformer-only DanceEnc of the paper's Table 2).
TEST(Encoder, WithoutConvsAStridedStackAveragesFrames) {
  Encoder encoder(small_convs(), kSmallTransformer, AttentionConfig{}, /*use_convs=*/false, /*use_transformer=*/false,
                  PaddedOutput::Kept);
  EXPECT_EQ(encoder->downsampling(), 8);
  EXPECT_EQ(encoder->right_reach(), 7);
  const torch::Tensor x = torch::randn({1, 12, 48});
  const torch::Tensor latent = encoder(x, torch::Tensor());
  ASSERT_EQ(latent.sizes(), (std::vector<std::int64_t>{1, 16, 6}));
  const torch::Tensor per_frame = torch::relu(encoder->linear(x.transpose(1, 2))).transpose(1, 2);  // [1, 16, 48]
  // A mean of 8 values of magnitude ≤ max|per_frame|: float32 rounding below 8 ε of it.
  const double tolerance = 8 * std::numeric_limits<float>::epsilon() * per_frame.abs().max().item<double>();
  EXPECT_LE((latent[0].select(1, 2) - per_frame[0].narrow(1, 16, 8).mean(1)).abs().max().item<double>(), tolerance);
}

TEST(Encoder, RejectsALengthThatIsNotAMultipleOfTheDownsampling) {
  Encoder encoder(small_convs(), kSmallTransformer, AttentionConfig{}, true, true, PaddedOutput::Kept);
  EXPECT_THROW(encoder(torch::randn({1, 12, 100}), torch::Tensor()), Error);
}

TEST(Encoder, RejectsASequenceTooShortForReflectionPadding) {
  Encoder encoder(small_convs(), kSmallTransformer, AttentionConfig{}, true, true, PaddedOutput::Kept);
  EXPECT_THROW(encoder(torch::randn({1, 12, 16}), torch::Tensor()), Error);  // 4 frames at the last level
}

TEST(Encoder, RejectsFeaturesWithTheWrongChannels) {
  Encoder encoder(small_convs(), kSmallTransformer, AttentionConfig{}, true, true, PaddedOutput::Kept);
  EXPECT_THROW(encoder(torch::randn({1, 13, 64}), torch::Tensor()), Error);
}

}  // namespace
}  // namespace dancepro::nn
