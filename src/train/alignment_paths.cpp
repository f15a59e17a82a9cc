#include "dancepro/train/alignment_paths.hpp"

#include <torch/torch.h>

#include "dancepro/align/best_match.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/progress.hpp"

namespace dancepro::train {
namespace {

// Calls `use(e)` for each copy of the set under a progress bar.
template <class Use>
void for_each_copy(const data::TrainingSet& set, const std::string& label, Use&& use) {
  io::Progress bar(label, set.size(), "dances");
  for (int e = 0; e < set.size(); ++e) {
    use(e);
    bar.advance();
  }
  bar.finish();
}

}  // namespace

std::vector<align::Path> predict_paths(nn::AlignNet& net, const data::TrainingSet& set,
                                       const c10::Device& device, bool bf16, DtwPlace dtw,
                                       const std::string& label) {
  std::vector<align::Path> paths;
  paths.reserve(set.size());
  for_each_copy(set, label, [&](int e) {
    const int professional = set.dances.amateurs[e].professional;
    paths.push_back(
        predict_alignment(net, set.motion_features[e], set.music[professional], set.frames(e), device, bf16, {.dtw = dtw})
            .path);
  });
  return paths;
}

std::vector<BestMatches> predict_best_matches(nn::AlignNet& net, const data::TrainingSet& set,
                                              const c10::Device& device, bool bf16, const std::string& label) {
  std::vector<BestMatches> matches;
  matches.reserve(set.size());
  for_each_copy(set, label, [&](int e) {
    const int frames = set.frames(e);
    const int professional = set.dances.amateurs[e].professional;
    const torch::Tensor block =
        predict_affinity(net, set.motion_features[e], set.music[professional], frames, device, bf16).cpu().contiguous();
    const Eigen::Map<const align::CostMatrix<float>> cost(block.data_ptr<float>(), frames, frames);
    matches.push_back(align::best_row_per_column(cost));
  });
  return matches;
}

std::vector<data::SparseAlignment> best_match_alignments(std::span<const BestMatches> matches,
                                                         const data::TrainingSet& set) {
  if (matches.size() != static_cast<std::size_t>(set.size())) throw Error("one set of best matches per copy of the set");
  std::vector<data::SparseAlignment> out;
  out.reserve(matches.size());
  for (int e = 0; e < set.size(); ++e) out.push_back(data::best_match_alignment(matches[e], set.frames(e)));
  return out;
}

std::vector<data::SparseAlignment> identity_alignments(const data::TrainingSet& set) {
  std::vector<data::SparseAlignment> out;
  out.reserve(static_cast<std::size_t>(set.size()));
  for (int e = 0; e < set.size(); ++e) out.push_back(data::identity_alignment(set.frames(e)));
  return out;
}

std::vector<data::SparseAlignment> path_alignments(std::span<const align::Path> paths,
                                                   const data::TrainingSet& set) {
  if (paths.size() != static_cast<std::size_t>(set.size())) throw Error("one path per copy of the set");
  std::vector<data::SparseAlignment> out;
  out.reserve(paths.size());
  for (int e = 0; e < set.size(); ++e) out.push_back(data::path_alignment(paths[e], set.frames(e)));
  return out;
}

}  // namespace dancepro::train
