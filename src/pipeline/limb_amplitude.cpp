#include "dancepro/pipeline/limb_amplitude.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::pipeline {
namespace {

// Canonical joints of the body frame.
constexpr int kHips = 0, kLeftHip = 1, kRightHip = 5, kSpine1 = 10;

// The body frame's axes as the columns of a rotation (body → world).
Eigen::Matrix3d body_frame(const CanonicalTrack& track, int t) {
  const Eigen::Vector3d across = track.at(t, kLeftHip) - track.at(t, kRightHip);
  const Eigen::Vector3d up = track.at(t, kSpine1) - track.at(t, kHips);
  if (across.norm() == 0) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d x = across.normalized();
  const Eigen::Vector3d y_raw = up - up.dot(x) * x;
  if (y_raw.norm() == 0) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d y = y_raw.normalized();
  Eigen::Matrix3d frame;
  frame << x, y, x.cross(y);
  return frame;
}

}  // namespace

std::vector<Eigen::Vector3d> limb_vectors(const CanonicalTrack& track, const FeedbackLimb& limb) {
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(track.frames));
  for (int t = 0; t < track.frames; ++t)
    out[static_cast<std::size_t>(t)] = body_frame(track, t).transpose() * (track.at(t, limb.effector) - track.at(t, limb.base));
  return out;
}

double limb_extent(std::span<const Eigen::Vector3d> vectors, int first, int end) {
  if (end - first < 2) return 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int t = first; t < end; ++t) mean += vectors[static_cast<std::size_t>(t)];
  mean /= end - first;
  double sum = 0;
  for (int t = first; t < end; ++t) sum += (vectors[static_cast<std::size_t>(t)] - mean).squaredNorm();
  return std::sqrt(sum / (end - first));
}

double leg_length(const CanonicalTrack& track) {
  constexpr int kLeftKnee = 2, kLeftAnkle = 3;
  if (track.frames < 1) return 0;
  double sum = 0;
  for (int t = 0; t < track.frames; ++t)
    sum += (track.at(t, kLeftHip) - track.at(t, kLeftKnee)).norm() + (track.at(t, kLeftKnee) - track.at(t, kLeftAnkle)).norm();
  return sum / track.frames;
}

std::vector<LimbAmplitude> limb_amplitudes(const CanonicalTrack& input_performed, const CanonicalTrack& output,
                                           std::span<const int> bounds, double still) {
  if (input_performed.frames != output.frames)
    throw Error("feedback: the input performed along the path has " + std::to_string(input_performed.frames) +
                " frames, the output " + std::to_string(output.frames));
  for (std::size_t k = 0; k < bounds.size(); ++k)
    if (bounds[k] < 0 || bounds[k] > output.frames || (k > 0 && bounds[k] <= bounds[k - 1]))
      throw Error("feedback: interval bounds must ascend within the " + std::to_string(output.frames) + " frames");
  std::vector<LimbAmplitude> out;
  for (std::size_t l = 0; l < kFeedbackLimbs.size(); ++l) {
    const std::vector<Eigen::Vector3d> in = limb_vectors(input_performed, kFeedbackLimbs[l]);
    const std::vector<Eigen::Vector3d> enhanced = limb_vectors(output, kFeedbackLimbs[l]);
    LimbAmplitude limb;
    limb.limb = static_cast<int>(l);
    double in_sum = 0, out_sum = 0;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
      AmplitudeInterval interval;
      interval.first = bounds[k];
      interval.end = bounds[k + 1];
      interval.input_extent = limb_extent(in, interval.first, interval.end);
      interval.output_extent = limb_extent(enhanced, interval.first, interval.end);
      if (interval.input_extent >= still && interval.input_extent > 0 && interval.output_extent > 0)
        interval.ratio = interval.output_extent / interval.input_extent;
      in_sum += interval.input_extent;
      out_sum += interval.output_extent;
      limb.intervals.push_back(interval);
    }
    // The mean extent per interval against `still`, so that it means the same as for one interval.
    const auto n = static_cast<double>(limb.intervals.size());
    if (n > 0 && in_sum / n >= still && in_sum > 0 && out_sum > 0) limb.ratio = out_sum / in_sum;
    out.push_back(std::move(limb));
  }
  return out;
}

}  // namespace dancepro::pipeline
