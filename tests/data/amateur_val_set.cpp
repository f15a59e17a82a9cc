#include "amateur_val_set.hpp"

#include <Eigen/Core>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/augment_output.hpp"
#include "dancepro/eval/pose_error.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::data::testing_data {
namespace {

std::vector<Eigen::Vector3d> positions(const std::vector<float>& d, const ProfessionalDance& p) {
  std::vector<Eigen::Vector3d> v(d.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Eigen::Vector3f(&d[3 * i]).cast<double>();
  motion::BoneLengths lengths{};
  for (int b = 0; b < kBoneCount; ++b) lengths[b + 1] = p.bone_lengths[b];
  return motion::positions_from_directions(v, lengths);
}

}  // namespace

const DanceSet& amateur_val_set() {
  static const DanceSet set = [] {
    AugmentOutputSource source;
    source.manifest = test::shared_dir() / "data/amateur_val/manifest.json";
    source.amateur_dir = test::amateur_val_bvh_dir();
    source.read_amateur_bvh = true;
    return read_augment_output(source, audio::exact_preset());
  }();
  return set;
}

double pose_error_between(const std::vector<float>& a, const std::vector<float>& b,
                          const ProfessionalDance& professional) {
  static constexpr int joints[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  return eval::pose_error(positions(a, professional), positions(b, professional), 21, joints);
}

}  // namespace dancepro::data::testing_data
