// The five limbs a dancer is told about (`enhance --feedback`, DESIGN §1) and which limb each point
// of a dance belongs to, so that the figure and the feedback's amplitude bars share colours.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "dancepro/motion/canonical.hpp"

namespace dancepro::view {

struct DancePoints;

inline constexpr int kLimbCount = 5;
// In the order the page lists them; feedback files name limbs by these keys.
inline constexpr std::array<std::string_view, kLimbCount> kLimbNames = {
    "left_arm", "right_arm", "left_leg", "right_leg", "spine_head"};

// The limb index of a limb key, or −1.
int limb_index(std::string_view name);

// The limb of canonical role c: the hips and the spine's roles are spine_head, each leg's four
// roles and each arm's four (shoulder joint to hand tip) their limb.
int limb_of_role(int role);

// Per point of `points`, the limb of the nearest role-playing joint at or above it (a tip takes
// its joint's), −1 where none is (a joint above the hips). `canonical` indexes `points`' joints.
std::vector<int> point_limbs(const DancePoints& points, const motion::CanonicalJoints& canonical);

}  // namespace dancepro::view
