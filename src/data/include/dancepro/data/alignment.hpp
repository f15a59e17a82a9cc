// Alignment matrices in the sparse form the batches are built from.
//
// W ∈ R^{T×T} has rows = amateur (motion) frames and columns = music frames, and every column
// sums to 1 (DESIGN §5.4 "Alignment matrix"): the enhancement network's warp Z = H·W resamples the
// amateur into music time. Stage 1 trains on the ground truth Gᵀ, whose column j holds at most
// two weights (at ⌊g_j⌋ and ⌈g_j⌉, g = gt_index); stage 2 on the column-normalised DTW path,
// whose column j holds 1/n at each of its n matched frames. Either has at most 2T entries, so a
// dense T × T matrix (36 MB at T = 3,000) is never built: the pooled latent-resolution matrix
// the network takes, and the triplet anchors, come straight from the entries.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dancepro/align/path.hpp"

namespace dancepro::data {

struct AlignmentEntry {
  std::int32_t row = 0;  // amateur frame
  std::int32_t col = 0;  // music frame
  float weight = 0;
};

struct SparseAlignment {
  int frames = 0;  // T: the matrix is T × T
  std::vector<AlignmentEntry> entries;
};

// Frames [start, start + length) of a copy and, with the same indices, of its music and its
// professional: what one batch item holds.
struct CropWindow {
  int start = 0;
  int length = 0;
};

// Gᵀ (augment::gt_matrix transposed, DESIGN §5.3 step 8): column j has ⌈g⌉ − g at row ⌊g⌋ and
// g − ⌊g⌋ at row ⌈g⌉ (one entry 1 when g is whole). Every g must lie in [0, T − 1] (dancepro::Error
// otherwise).
SparseAlignment gt_alignment(std::span<const double> gt_index);

// The column-normalised path matrix (align::PathMatrix::ColumnNormalised): 1/n at each of the n
// path cells of a column. Checks the path (align::check_path).
SparseAlignment path_alignment(const align::Path& path, int frames);

// W/O DTW (the paper's Table 2): column j holds 1 at row rows[j], the music frame's best match.
// One row per column, each in [0, frames) (dancepro::Error otherwise).
SparseAlignment best_match_alignment(std::span<const std::int64_t> rows, int frames);

// W/O Alignment: the identity, music frame j matched to amateur frame j.
SparseAlignment identity_alignment(int frames);

// The window's block of W with the window's own indices. Entries of the window's columns whose
// row lies outside it are moved to the nearest row inside (the first or last frame of the
// window), so every column still sums to 1: at a crop's edges the music is matched to the
// nearest amateur frame the batch has. (The authors never crop: T̄ = 3,000 holds every dance.)
SparseAlignment crop_alignment(const SparseAlignment& alignment, CropWindow window);

// Adds W pooled to latent resolution into `out` (row-major (T̄/F) × (T̄/F)): each entry adds
// weight/F to block (row/F, col/F) — the same as nn::pool_alignment of the dense matrix (block sum
// divided by F), which keeps columns stochastic. With `identity_padding` the padded frames
// T…T̄−1 are matched to themselves (stage 2, DESIGN §5.4: "the identity there"); otherwise W is
// zero there (stage 1). `total_length` (T̄) must be a multiple of F and at least T.
void add_pooled_alignment(const SparseAlignment& alignment, int total_length, int factor,
                          bool identity_padding, std::span<float> out);

// The frames of a T-frame sequence (frame-major, `channels` values a frame) resampled into music
// time by W at the frame rate: music frame j is Σ_i W[i, j] · x_i — the warp of DESIGN §5.4 before
// any pooling, which the residual enhancement network adds its correction to. T × channels out.
std::vector<float> warp_frames(const SparseAlignment& alignment, std::span<const float> frames, int channels);

// The triplet anchors c_t = argmax_j W[t, j] for every row t (the first maximum; 0 for a row
// without entries), as nn::anchor_indices computes them from the dense matrix.
std::vector<std::int64_t> anchor_indices(const SparseAlignment& alignment);

}  // namespace dancepro::data
