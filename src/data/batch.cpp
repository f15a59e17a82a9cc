#include "dancepro/data/batch.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>

#include "dancepro/io/error.hpp"
#include "dancepro/io/hashing.hpp"
#include "dancepro/io/parallel_for.hpp"

namespace dancepro::data {
namespace {

// An integer in [0, n) from 64 random bits; the modulo bias, below n / 2^64, is immaterial for
// the n (≤ a few thousand) used here.
std::uint64_t below(std::uint64_t bits, std::uint64_t n) { return bits % n; }

// Copies frames [start, start + length) of a frames × channels array into the channel-first
// block [channels, T̄] of item b of `out` (zeros elsewhere).
void put_channels_first(const std::vector<float>& frames_by_channels, int channels, CropWindow w,
                        torch::Tensor& out, std::int64_t b) {
  const std::int64_t total = out.size(2);
  float* dst = out.data_ptr<float>() + b * channels * total;
  const float* src = frames_by_channels.data() + static_cast<std::size_t>(w.start) * channels;
  for (int t = 0; t < w.length; ++t)
    for (int c = 0; c < channels; ++c) dst[c * total + t] = src[t * channels + c];
}

}  // namespace

BatchLayout parse_batch_layout(const std::string& name, const std::string& key) {
  if (name == "padded") return BatchLayout::Padded;
  if (name == "bucketed") return BatchLayout::Bucketed;
  throw Error(key + ": expected padded or bucketed, got '" + name + "'");
}

std::int64_t batches_per_epoch(int examples, int batch_size) {
  if (batch_size < 1) throw Error("batch size must be at least 1");
  return (static_cast<std::int64_t>(examples) + batch_size - 1) / batch_size;
}

std::vector<std::vector<int>> bucketed_epoch_batches(std::uint64_t seed, std::int64_t epoch,
                                                     std::span<const int> lengths, std::span<const int> dances,
                                                     int batch_size, int pool_batches) {
  if (pool_batches < 1) throw Error("data.bucket_pool: must be at least 1 batch");
  const int examples = static_cast<int>(lengths.size());
  if (examples == 0) return {};
  if (!dances.empty() && dances.size() != lengths.size()) throw Error("bucketed batches: one dance per example");
  // The padded layout's permutation (one batch of everything), so that both layouts draw the
  // same order and only the grouping differs.
  std::vector<int> order = epoch_batches(seed, epoch, examples, examples).front();
  if (!dances.empty()) {  // rounds: the k-th copy of each dance, in the permutation's order
    std::vector<int> round(static_cast<std::size_t>(examples));
    std::unordered_map<int, int> seen;
    for (const int e : order) round[e] = seen[dances[e]]++;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return round[a] < round[b]; });
  }
  const std::int64_t pool = static_cast<std::int64_t>(pool_batches) * batch_size;
  std::vector<std::vector<int>> batches;
  for (std::int64_t first = 0; first < examples; first += pool) {
    const auto begin = order.begin() + first, end = order.begin() + std::min<std::int64_t>(examples, first + pool);
    std::stable_sort(begin, end, [&](int a, int b) { return lengths[a] < lengths[b]; });
    for (auto b = begin; b < end; b += std::min<std::int64_t>(batch_size, end - b))
      batches.emplace_back(b, b + std::min<std::int64_t>(batch_size, end - b));
  }
  // Shuffle the batches, so that an epoch does not run from short to long pools' ends in a
  // pattern, and the one smaller batch is not always at the same place.
  std::uint64_t state = io::derive_seed(seed ^ 0x6275636bull, {static_cast<std::uint64_t>(epoch)});
  for (std::size_t i = batches.size(); i > 1; --i) {
    state = io::splitmix64(state);
    std::swap(batches[i - 1], batches[below(state, i)]);
  }
  return batches;
}

BatchPlan plan_batch(const TrainingSet& set, std::uint64_t seed, std::int64_t epoch, std::int64_t index,
                     const BatchingOptions& options, const std::function<int(int)>& needed_length,
                     int multiple) {
  const int total = options.total_length;
  std::vector<std::vector<int>> batches;
  if (options.layout == BatchLayout::Padded) {
    batches = epoch_batches(seed, epoch, set.size(), options.batch_size);
  } else {
    // A window's length does not depend on where it is cropped: sort by it before cropping.
    std::vector<int> lengths(static_cast<std::size_t>(set.size())), dances(lengths.size());
    for (int e = 0; e < set.size(); ++e) {
      lengths[e] = std::min(set.frames(e), total);
      dances[e] = set.dances.amateurs[e].professional;
    }
    batches = bucketed_epoch_batches(seed, epoch, lengths, dances, options.batch_size, options.pool_batches);
  }
  if (index < 0 || index >= static_cast<std::int64_t>(batches.size()))
    throw Error("batch " + std::to_string(index) + " of an epoch of " + std::to_string(batches.size()));
  BatchPlan plan;
  plan.examples = std::move(batches[static_cast<std::size_t>(index)]);
  int longest = 0;
  for (const int e : plan.examples) {
    plan.windows.push_back(crop_window(set.frames(e), total, options.random_crop, seed, epoch, e));
    longest = std::max(longest, plan.windows.back().length);
  }
  plan.padded_length = total;
  if (options.layout == BatchLayout::Bucketed) {
    const int needed = (needed_length(longest) + multiple - 1) / multiple * multiple;
    plan.padded_length = std::min(total, needed);
  }
  return plan;
}

BatchRequest align_request(int total_length) {
  BatchRequest r;
  r.total_length = total_length;
  r.align = true;
  return r;
}

BatchRequest enhance_request(int total_length, int latent_factor, bool identity_padding) {
  BatchRequest r;
  r.total_length = total_length;
  r.enhance = true;
  r.latent_factor = latent_factor;
  r.identity_padding = identity_padding;
  return r;
}

std::vector<std::vector<int>> epoch_batches(std::uint64_t seed, std::int64_t epoch, int examples,
                                            int batch_size) {
  if (batch_size < 1) throw Error("batch size must be at least 1");
  std::vector<int> order(examples);
  std::iota(order.begin(), order.end(), 0);
  std::uint64_t state = io::derive_seed(seed, {static_cast<std::uint64_t>(epoch)});
  for (int i = examples - 1; i > 0; --i) {  // Fisher–Yates
    state = io::splitmix64(state);
    std::swap(order[i], order[below(state, static_cast<std::uint64_t>(i) + 1)]);
  }
  std::vector<std::vector<int>> batches;
  for (int first = 0; first < examples; first += batch_size)
    batches.emplace_back(order.begin() + first, order.begin() + std::min(examples, first + batch_size));
  return batches;
}

CropWindow crop_window(int frames, int total_length, bool random, std::uint64_t seed,
                       std::int64_t epoch, int example) {
  if (frames <= total_length) return {0, frames};
  if (!random) return {0, total_length};
  const std::uint64_t bits = io::derive_seed(
      seed ^ 0x63726f70ull, {static_cast<std::uint64_t>(epoch), static_cast<std::uint64_t>(example)});
  return {static_cast<int>(below(bits, static_cast<std::uint64_t>(frames - total_length) + 1)), total_length};
}

Batch make_batch(const TrainingSet& set, std::span<const int> examples,
                 std::span<const CropWindow> windows, const BatchRequest& request,
                 std::span<const SparseAlignment> alignments) {
  if (examples.size() != windows.size()) throw Error("make_batch: one window per example");
  if (!alignments.empty() && alignments.size() != static_cast<std::size_t>(set.size()))
    throw Error("make_batch: one alignment per example of the set");
  const auto size = static_cast<std::int64_t>(examples.size());
  const int total = request.total_length;
  if (request.enhance && total % request.latent_factor != 0)
    throw Error("total_length " + std::to_string(total) + " is not a multiple of " +
                std::to_string(request.latent_factor) + ", DanceEnc's downsampling");
  Batch batch;
  batch.examples.assign(examples.begin(), examples.end());
  batch.windows.assign(windows.begin(), windows.end());
  batch.padding = torch::ones({size, total}, torch::kBool);
  const auto zeros = [&](int channels) { return torch::zeros({size, channels, total}, torch::kFloat32); };
  if (request.align) {
    batch.motion_features = zeros(kMotionFeatureChannels);
    batch.music = zeros(kMelBands);
    batch.anchors = torch::zeros({size, total}, torch::kInt64);
  }
  const int latent = total / request.latent_factor;
  if (request.enhance) {
    batch.amateur_directions = zeros(kDirectionChannels);
    batch.professional_directions = zeros(kDirectionChannels);
    batch.bone_lengths = torch::zeros({size, kBoneCount}, torch::kFloat32);
    batch.alignment = torch::zeros({size, latent, latent}, torch::kFloat32);
    if (request.warped_directions) batch.warped_directions = zeros(kDirectionChannels);
  }
  const auto fill = [&](std::int64_t b) {
    const int e = examples[b];
    const CropWindow w = windows[b];
    const AmateurCopy& copy = set.dances.amateurs[e];
    const ProfessionalDance& pro = set.dances.professionals[copy.professional];
    const SparseAlignment& full = alignments.empty() ? set.gt_alignment[e] : alignments[e];
    std::fill_n(batch.padding.data_ptr<bool>() + b * total, w.length, false);
    if (request.align) {
      put_channels_first(set.motion_features[e], kMotionFeatureChannels, w, batch.motion_features, b);
      put_channels_first(set.music[copy.professional], kMelBands, w, batch.music, b);
      const std::vector<std::int64_t> anchors = anchor_indices(full);
      auto* out = batch.anchors.data_ptr<std::int64_t>() + b * total;
      for (int t = 0; t < w.length; ++t)
        out[t] = std::clamp<std::int64_t>(anchors[w.start + t] - w.start, 0, w.length - 1);
    }
    if (request.enhance) {
      put_channels_first(copy.directions, kDirectionChannels, w, batch.amateur_directions, b);
      put_channels_first(pro.directions, kDirectionChannels, w, batch.professional_directions, b);
      std::copy(pro.bone_lengths.begin(), pro.bone_lengths.end(), batch.bone_lengths.data_ptr<float>() + b * kBoneCount);
      const SparseAlignment cropped = crop_alignment(full, w);
      add_pooled_alignment(cropped, total, request.latent_factor, request.identity_padding,
                           std::span<float>(batch.alignment.data_ptr<float>() + b * latent * latent,
                                            static_cast<std::size_t>(latent) * latent));
      if (request.warped_directions) {
        const std::span<const float> window(copy.directions.data() + static_cast<std::size_t>(w.start) * kDirectionChannels,
                                            static_cast<std::size_t>(w.length) * kDirectionChannels);
        put_channels_first(warp_frames(cropped, window, kDirectionChannels), kDirectionChannels, {0, w.length},
                           batch.warped_directions, b);
      }
    }
  };
  // Validate every window first, so that worker threads only copy.
  for (std::int64_t b = 0; b < size; ++b) {
    const int e = examples[b];
    const CropWindow w = windows[b];
    if (e < 0 || e >= set.size()) throw Error("make_batch: example " + std::to_string(e) + " is not in the set");
    const int frames = set.frames(e);
    if (w.start < 0 || w.length < 1 || w.start + w.length > frames || w.length > total)
      throw Error("make_batch: window [" + std::to_string(w.start) + ", " + std::to_string(w.start + w.length) +
                  ") does not fit example " + std::to_string(e) + " (" + std::to_string(frames) + " frames) in T̄ = " +
                  std::to_string(total));
    batch.real_frames += w.length;
  }
  io::parallel_for(static_cast<std::size_t>(size), request.threads,
                   [&](std::size_t b) { fill(static_cast<std::int64_t>(b)); });
  return batch;
}

}  // namespace dancepro::data
