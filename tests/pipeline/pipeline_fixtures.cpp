#include "pipeline_fixtures.hpp"

#include <gtest/gtest.h>

#include <map>

#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::pipeline::testing {

const Enhancer& shipped_enhancer() {
  static const Enhancer enhancer(load_models(default_model_dir(), true, true, c10::Device(c10::kCPU)),
                                 c10::Device(c10::kCPU));
  return enhancer;
}

const ValInputs& val_inputs(int index) {
  static std::map<int, ValInputs> cache;
  auto it = cache.find(index);
  if (it == cache.end()) {
    ValInputs inputs;
    inputs.files = test::val_dance(index);
    inputs.bvh = motion::read_bvh(inputs.files.bvh);
    inputs.song = audio::decode_audio(inputs.files.song);
    it = cache.emplace(index, std::move(inputs)).first;
  }
  return it->second;
}

std::vector<Eigen::Vector3d> positions(const motion::BvhFile& bvh) {
  return motion::global_positions(motion::motion_from_bvh(bvh));
}

double frame_distance(const std::vector<Eigen::Vector3d>& x, int a, const std::vector<Eigen::Vector3d>& y, int b,
                      int joints) {
  double worst = 0;
  for (int j = 0; j < joints; ++j)
    worst = std::max(worst, (x[static_cast<std::size_t>(a) * joints + j] - y[static_cast<std::size_t>(b) * joints + j]).norm());
  return worst;
}

void expect_same_layout(const motion::BvhFile& a, const motion::BvhFile& b) {
  ASSERT_EQ(a.joint_count(), b.joint_count());
  for (int j = 0; j < a.joint_count(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].offset, b.joints[j].offset) << a.joints[j].name;
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels) << a.joints[j].name;
    EXPECT_EQ(a.joints[j].end_site, b.joints[j].end_site) << a.joints[j].name;
  }
}

}  // namespace dancepro::pipeline::testing
