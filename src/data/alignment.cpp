#include "dancepro/data/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::data {

SparseAlignment gt_alignment(std::span<const double> gt_index) {
  SparseAlignment w{static_cast<int>(gt_index.size()), {}};
  w.entries.reserve(2 * gt_index.size());
  const double last = static_cast<double>(gt_index.size()) - 1.0;
  for (std::size_t j = 0; j < gt_index.size(); ++j) {
    const double g = gt_index[j];
    if (!(g >= 0.0 && g <= last))
      throw Error("gt_index[" + std::to_string(j) + "] = " + std::to_string(g) +
                  " lies outside the dance's frames");
    const double lo = std::floor(g), hi = std::ceil(g);
    const auto col = static_cast<std::int32_t>(j);
    if (lo == hi) {
      w.entries.push_back({static_cast<std::int32_t>(lo), col, 1.0f});
    } else {
      w.entries.push_back({static_cast<std::int32_t>(lo), col, static_cast<float>(hi - g)});
      w.entries.push_back({static_cast<std::int32_t>(hi), col, static_cast<float>(g - lo)});
    }
  }
  return w;
}

SparseAlignment path_alignment(const align::Path& path, int frames) {
  align::check_path(path, frames, frames);
  std::vector<int> per_column(frames, 0);
  for (const auto& step : path) ++per_column[step.col];
  SparseAlignment w{frames, {}};
  w.entries.reserve(path.size());
  for (const auto& step : path) {
    const auto col = static_cast<std::int32_t>(step.col);
    w.entries.push_back({static_cast<std::int32_t>(step.row), col, 1.0f / static_cast<float>(per_column[col])});
  }
  return w;
}

SparseAlignment best_match_alignment(std::span<const std::int64_t> rows, int frames) {
  if (rows.size() != static_cast<std::size_t>(frames))
    throw Error("best matches: " + std::to_string(rows.size()) + " for " + std::to_string(frames) + " music frames");
  SparseAlignment w{frames, {}};
  w.entries.reserve(rows.size());
  for (int j = 0; j < frames; ++j) {
    if (rows[j] < 0 || rows[j] >= frames)
      throw Error("best match of music frame " + std::to_string(j) + " is amateur frame " + std::to_string(rows[j]) +
                  ", outside the " + std::to_string(frames) + " frames");
    w.entries.push_back({static_cast<std::int32_t>(rows[j]), j, 1.0f});
  }
  return w;
}

SparseAlignment identity_alignment(int frames) {
  SparseAlignment w{frames, {}};
  w.entries.reserve(static_cast<std::size_t>(frames));
  for (int j = 0; j < frames; ++j) w.entries.push_back({j, j, 1.0f});
  return w;
}

SparseAlignment crop_alignment(const SparseAlignment& alignment, CropWindow window) {
  if (window.start == 0 && window.length == alignment.frames) return alignment;
  SparseAlignment w{window.length, {}};
  const int first = window.start, last = window.start + window.length - 1;
  for (const auto& e : alignment.entries) {
    if (e.col < first || e.col > last) continue;
    w.entries.push_back({std::clamp(e.row, first, last) - first, e.col - first, e.weight});
  }
  return w;
}

void add_pooled_alignment(const SparseAlignment& alignment, int total_length, int factor,
                          bool identity_padding, std::span<float> out) {
  const int latent = total_length / factor;
  if (total_length % factor != 0 || total_length < alignment.frames ||
      out.size() != static_cast<std::size_t>(latent) * latent)
    throw Error("pooled alignment: T̄ = " + std::to_string(total_length) +
                " must be a multiple of " + std::to_string(factor) + " and hold " +
                std::to_string(alignment.frames) + " frames");
  const float scale = 1.0f / static_cast<float>(factor);
  for (const auto& e : alignment.entries)
    out[static_cast<std::size_t>(e.row / factor) * latent + e.col / factor] += e.weight * scale;
  if (identity_padding)
    for (int i = alignment.frames; i < total_length; ++i)
      out[static_cast<std::size_t>(i / factor) * latent + i / factor] += scale;
}

std::vector<float> warp_frames(const SparseAlignment& alignment, std::span<const float> frames, int channels) {
  const auto width = static_cast<std::size_t>(channels);
  if (channels < 1 || frames.size() != static_cast<std::size_t>(alignment.frames) * width)
    throw Error("warp_frames: expected " + std::to_string(alignment.frames) + " frames of " +
                std::to_string(channels) + " values, got " + std::to_string(frames.size()) + " values");
  std::vector<float> warped(frames.size(), 0.0f);
  for (const auto& e : alignment.entries) {
    const float* in = frames.data() + static_cast<std::size_t>(e.row) * width;
    float* out = warped.data() + static_cast<std::size_t>(e.col) * width;
    for (std::size_t c = 0; c < width; ++c) out[c] += e.weight * in[c];
  }
  return warped;
}

std::vector<std::int64_t> anchor_indices(const SparseAlignment& alignment) {
  std::vector<std::int64_t> anchor(alignment.frames, 0);
  std::vector<float> best(alignment.frames, 0.0f);  // an all-zero row keeps anchor 0
  for (const auto& e : alignment.entries) {
    float& b = best[e.row];
    std::int64_t& a = anchor[e.row];
    if (e.weight > b || (e.weight == b && e.weight > 0.0f && e.col < a)) {
      b = e.weight;
      a = e.col;
    }
  }
  return anchor;
}

}  // namespace dancepro::data
