// What the pipeline tests share: the shipped models loaded once per process, a validation dance
// and its song decoded once, and comparisons of poses.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dancepro/audio/decode.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/pipeline/enhance.hpp"
#include "support/dancer_files.hpp"

namespace dancepro::pipeline::testing {

// The shipped models on the CPU, both networks.
const Enhancer& shipped_enhancer();

// Validation dance `index` of ../shared (426–720 frames) and its song, read once.
struct ValInputs {
  test::SharedDance files;
  motion::BvhFile bvh;
  audio::Audio song;
};
const ValInputs& val_inputs(int index = 0);

// Global FK positions of every joint of a BVH, frames × joints.
std::vector<Eigen::Vector3d> positions(const motion::BvhFile& bvh);

// The largest distance between frame `a` of `x` and frame `b` of `y` (same skeleton).
double frame_distance(const std::vector<Eigen::Vector3d>& x, int a, const std::vector<Eigen::Vector3d>& y, int b,
                      int joints);

// Whether two files have the same hierarchy: names, parents, offsets, channels and End Sites.
void expect_same_layout(const motion::BvhFile& a, const motion::BvhFile& b);

}  // namespace dancepro::pipeline::testing
