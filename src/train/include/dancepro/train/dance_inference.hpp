// The two networks on one dance, as validation, fine-tuning and `enhance` run them (one code path,
// so the tools and the library give the same numbers).
//
// Alignment (DESIGN §5.4, §5.5): MotionEnc and MusicEnc on the dance alone, padded to the
// network's padding-independent length rounded up to 8 frames (L + 48 for the paper's stride-1
// encoders: their real outputs do not depend on the padding from there on, and with padding in the
// tensor the normalisation's minimum is 0, so the path is the one the authors' T̄ = 3,000 batch of
// one gives); the affinity min–max normalised as the authors do; their DTW on the L × L block.
// Enhancement: DanceEnc on the dance alone, padded to its padding-independent length
// (8⌊(L−1)/8⌋ + 128 for the paper's network), with the alignment pooled as the network takes it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <c10/core/Device.h>
#include <torch/types.h>

#include "dancepro/align/path.hpp"
#include "dancepro/data/alignment.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/enhance_net.hpp"

namespace dancepro::train {

enum class DtwPlace {
  Cpu,   // align::dtw on the host (float64 accumulation)
  Cuda,  // align::dtw_cuda on the device (identical paths); CUDA builds only
};

// "auto" (CUDA when `device` is CUDA and the build has the kernel), "cpu" or "cuda"; throws
// dancepro::Error for "cuda" in a build or on a device without it.
DtwPlace parse_dtw_place(const std::string& name, const c10::Device& device);

struct AlignmentPrediction {
  align::Path path;     // rows: motion frames, columns: music frames
  torch::Tensor affinity;  // the normalised L × L affinity (float32, CPU) when asked for, else undefined
};

// `motion_features`: frames × 126, `music`: frames × 80, both frame-major. `net` runs in eval mode
// without gradients (its mode is restored); `bf16` autocasts the encoders on CUDA (the affinity
// is taken in float32 from their outputs).
// The min–max normalised affinity's L × L block (float32, on `device`): what DTW and the best
// matches take.
torch::Tensor predict_affinity(nn::AlignNet& net, std::span<const float> motion_features, std::span<const float> music,
                               int frames, const c10::Device& device, bool bf16);

struct PathOptions {
  DtwPlace dtw = DtwPlace::Cpu;
  // A Sakoe–Chiba band: the path keeps |i − j| ≤ band_frames (DTW on the host then); 0 lets it
  // visit every cell, as the authors' DTW does.
  int band_frames = 0;
  bool keep_affinity = false;
};

AlignmentPrediction predict_alignment(nn::AlignNet& net, std::span<const float> motion_features,
                                      std::span<const float> music, int frames, const c10::Device& device,
                                      bool bf16, const PathOptions& options);

// The enhancement network's output for `directions` (frames × 60) warped by `alignment` (a
// frames × frames W, rows amateur frames; identity_padding as in data::BatchRequest): frames × 60,
// frame-major, raw (not normalised).
std::vector<float> enhance_directions(nn::EnhanceNet& net, std::span<const float> directions, int frames,
                                      const data::SparseAlignment& alignment, bool identity_padding,
                                      const c10::Device& device, bool bf16);

}  // namespace dancepro::train
