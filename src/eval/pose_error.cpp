#include "dancepro/eval/pose_error.hpp"

#include <numeric>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {

std::vector<double> pose_error_per_frame(std::span<const Eigen::Vector3d> a,
                                         std::span<const Eigen::Vector3d> b, int joint_count,
                                         std::span<const int> joints) {
  if (joint_count <= 0) throw Error("pose error: joint count must be positive");
  if (a.size() != b.size())
    throw Error("pose error: " + std::to_string(a.size()) + " positions against " +
                std::to_string(b.size()));
  const auto stride = static_cast<std::size_t>(joint_count);
  if (a.empty() || a.size() % stride != 0)
    throw Error("pose error: " + std::to_string(a.size()) + " positions are not whole frames of " +
                std::to_string(joint_count) + " joints");
  if (joints.empty()) throw Error("pose error: no joints selected");
  for (const int j : joints)
    if (j < 0 || j >= joint_count)
      throw Error("pose error: joint " + std::to_string(j) + " outside " + std::to_string(joint_count));

  const std::size_t frames = a.size() / stride;
  std::vector<double> error(frames);
  for (std::size_t t = 0; t < frames; ++t) {
    double sum = 0;
    for (const int j : joints) {
      const std::size_t k = t * stride + static_cast<std::size_t>(j);
      sum += (a[k] - b[k]).norm();
    }
    error[t] = sum / static_cast<double>(joints.size());
  }
  return error;
}

double pose_error(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                  int joint_count, std::span<const int> joints) {
  const std::vector<double> error = pose_error_per_frame(a, b, joint_count, joints);
  return std::accumulate(error.begin(), error.end(), 0.0) / static_cast<double>(error.size());
}

}  // namespace dancepro::eval
