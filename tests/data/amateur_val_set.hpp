// The shared amateur_val folder (the authors' 80 val copies, ../shared/data/amateur_val) read
// once per test process with data::read_augment_output, directions included — the real data the
// data tests check their claims on.
#pragma once

#include <filesystem>

#include "dancepro/data/dance_set.hpp"

namespace dancepro::data::testing_data {

// Read once per test process; the copies' BVHs come from test::amateur_val_bvh_dir().
const DanceSet& amateur_val_set();

// PoseError (DESIGN §6.7 default) between two direction arrays (frames × 60) of `professional`'s
// skeleton: root-centred positions of the 20 non-root canonical joints, mean over frames and joints.
double pose_error_between(const std::vector<float>& a, const std::vector<float>& b,
                          const ProfessionalDance& professional);

}  // namespace dancepro::data::testing_data
