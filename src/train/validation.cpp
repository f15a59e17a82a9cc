#include "dancepro/train/validation.hpp"

#include <torch/torch.h>

#include <numeric>

#include "dancepro/eval/pose_error.hpp"
#include "dancepro/eval/time_error.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/train/dance_inference.hpp"

namespace dancepro::train {
namespace {

constexpr std::array<int, 20> kNonRootJoints = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10,
                                                11, 12, 13, 14, 15, 16, 17, 18, 19, 20};

// get_glb of frames × 60 directions: frames × 21 root-centred positions.
std::vector<Eigen::Vector3d> positions_of(const float* directions, int frames,
                                          const data::ProfessionalDance& professional) {
  std::vector<Eigen::Vector3d> d(static_cast<std::size_t>(frames) * data::kBoneCount);
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = Eigen::Vector3f(directions + 3 * i).cast<double>();
  motion::BoneLengths lengths{};
  for (int b = 0; b < data::kBoneCount; ++b) lengths[b + 1] = professional.bone_lengths[b];
  return motion::positions_from_directions(d, lengths);
}

double pose_error_of(const float* directions, const data::ProfessionalDance& professional) {
  const auto a = positions_of(directions, professional.frames, professional);
  const auto b = positions_of(professional.directions.data(), professional.frames, professional);
  return eval::pose_error(a, b, motion::kCanonicalJointCount, kNonRootJoints);
}

double mean_of(const std::vector<double>& values) {
  if (values.empty()) throw Error("validation set is empty");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

}  // namespace

double mean_time_error(std::span<const align::Path> paths, const data::TrainingSet& set) {
  if (paths.size() != static_cast<std::size_t>(set.size())) throw Error("one path per validation copy");
  std::vector<double> errors;
  for (int e = 0; e < set.size(); ++e) {
    const int frames = set.frames(e);
    errors.push_back(eval::time_error(align::mean_row_per_column(paths[e], frames, frames),
                                      set.dances.amateurs[e].gt_index));
  }
  return mean_of(errors);
}

double mean_time_error(std::span<const std::vector<std::int64_t>> matches, const data::TrainingSet& set) {
  if (matches.size() != static_cast<std::size_t>(set.size())) throw Error("one set of matches per validation copy");
  std::vector<double> errors;
  for (int e = 0; e < set.size(); ++e) {
    const std::vector<double> predicted(matches[e].begin(), matches[e].end());
    errors.push_back(eval::time_error(predicted, set.dances.amateurs[e].gt_index));
  }
  return mean_of(errors);
}

double mean_pose_error(nn::EnhanceNet& net, const data::TrainingSet& set,
                       std::span<const data::SparseAlignment> alignments, bool identity_padding,
                       const c10::Device& device, bool bf16) {
  if (!alignments.empty() && alignments.size() != static_cast<std::size_t>(set.size()))
    throw Error("mean_pose_error: one alignment per copy of the set");
  std::vector<double> errors;
  for (int e = 0; e < set.size(); ++e) {
    const data::AmateurCopy& copy = set.dances.amateurs[e];
    const std::vector<float> directions =
        enhance_directions(net, copy.directions, set.frames(e), alignments.empty() ? set.gt_alignment[e] : alignments[e],
                           identity_padding, device, bf16);
    errors.push_back(pose_error_of(directions.data(), set.dances.professionals[copy.professional]));
  }
  return mean_of(errors);
}

double input_time_error(const data::TrainingSet& set) {
  std::vector<double> errors;
  for (const auto& copy : set.dances.amateurs)
    errors.push_back(eval::time_error(eval::identity_alignment(static_cast<std::int64_t>(copy.gt_index.size())), copy.gt_index));
  return mean_of(errors);
}

double input_pose_error(const data::TrainingSet& set) {
  std::vector<double> errors;
  for (const auto& copy : set.dances.amateurs)
    errors.push_back(pose_error_of(copy.directions.data(), set.dances.professionals[copy.professional]));
  return mean_of(errors);
}

}  // namespace dancepro::train
