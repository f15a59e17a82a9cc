#include "dancepro/train/autocast.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace dancepro::train {
namespace {

// CPU runs stay float32 (and deterministic): the scope does nothing there.
TEST(Autocast, IsInactiveOnTheCpu) {
  const AutocastScope scope(c10::Device(c10::kCPU), true);
  EXPECT_FALSE(scope.active());
  const auto y = torch::matmul(torch::ones({2, 3}), torch::ones({3, 2}));
  EXPECT_EQ(y.scalar_type(), torch::kFloat32);
}

TEST(Autocast, CanBeSwitchedOff) {
  const AutocastScope scope(c10::Device(c10::kCUDA, 0), false);
  EXPECT_FALSE(scope.active());
}

}  // namespace
}  // namespace dancepro::train
