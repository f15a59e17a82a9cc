// Pose Error (DESIGN §6.3): the mean Euclidean distance between corresponding joint positions of
// two motions, frame t against frame t.
//
// Positions are frames × joints, row-major (positions[t * joint_count + j]), in file (skeleton)
// units — the layout of motion::global_positions / root_relative_positions. Which positions are
// compared is the caller's choice, and it is what the §6.7 options name: root-centred positions
// (the default; root translation removed, root rotation kept) or global ones, over the 20
// non-root canonical joints (the default) or all 21. Both inputs must already be in music time
// (an enhanced output is; the untouched input is compared at the same frame index).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace dancepro::eval {

// Per frame t: (1/|joints|) Σ_{j ∈ joints} ‖a[t,j] − b[t,j]‖₂. `joints` index the joint axis of
// both arrays. Throws dancepro::Error if the arrays differ in size, are not a whole number of
// frames, or a joint index is out of range, or `joints` is empty.
std::vector<double> pose_error_per_frame(std::span<const Eigen::Vector3d> a,
                                         std::span<const Eigen::Vector3d> b, int joint_count,
                                         std::span<const int> joints);

// PE of one dance: the mean of pose_error_per_frame over all frames (skeleton units).
double pose_error(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                  int joint_count, std::span<const int> joints);

}  // namespace dancepro::eval
