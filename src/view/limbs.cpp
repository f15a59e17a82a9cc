#include "dancepro/view/limbs.hpp"

#include <stdexcept>

#include "dancepro/view/dance_points.hpp"

namespace dancepro::view {

int limb_index(std::string_view name) {
  for (int i = 0; i < kLimbCount; ++i)
    if (kLimbNames[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

int limb_of_role(int role) {
  // Canonical order (canonical.hpp): hips; left leg 1–4; right leg 5–8; spine, spine1, neck,
  // head 9–12; left arm 13–16; right arm 17–20.
  if (role < 0 || role >= motion::kCanonicalJointCount) throw std::out_of_range("limb_of_role");
  if (role >= 1 && role <= 4) return limb_index("left_leg");
  if (role >= 5 && role <= 8) return limb_index("right_leg");
  if (role >= 13 && role <= 16) return limb_index("left_arm");
  if (role >= 17) return limb_index("right_arm");
  return limb_index("spine_head");
}

std::vector<int> point_limbs(const DancePoints& points, const motion::CanonicalJoints& canonical) {
  std::vector<int> role_of_point(static_cast<std::size_t>(points.point_count()), -1);
  for (int r = 0; r < motion::kCanonicalJointCount; ++r) {
    const int joint = canonical[static_cast<std::size_t>(r)];
    if (joint >= 0 && joint < points.point_count()) role_of_point[static_cast<std::size_t>(joint)] = r;
  }
  // Parents precede their children, so one pass in point order sees every parent's limb first.
  std::vector<int> limbs(static_cast<std::size_t>(points.point_count()), -1);
  for (int p = 0; p < points.point_count(); ++p) {
    const auto i = static_cast<std::size_t>(p);
    if (role_of_point[i] >= 0)
      limbs[i] = limb_of_role(role_of_point[i]);
    else if (points.parents[i] >= 0)
      limbs[i] = limbs[static_cast<std::size_t>(points.parents[i])];
  }
  return limbs;
}

}  // namespace dancepro::view
