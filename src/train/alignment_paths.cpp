#include "dancepro/train/alignment_paths.hpp"

#include "dancepro/io/error.hpp"
#include "dancepro/io/progress.hpp"

namespace dancepro::train {

std::vector<align::Path> predict_paths(nn::AlignNet& net, const data::TrainingSet& set,
                                       const c10::Device& device, bool bf16, DtwPlace dtw,
                                       const std::string& label) {
  std::vector<align::Path> paths;
  paths.reserve(set.size());
  io::Progress bar(label, set.size(), "dances");
  for (int e = 0; e < set.size(); ++e) {
    const int professional = set.dances.amateurs[e].professional;
    paths.push_back(
        predict_alignment(net, set.motion_features[e], set.music[professional], set.frames(e), device, bf16, dtw).path);
    bar.advance();
  }
  bar.finish();
  return paths;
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
