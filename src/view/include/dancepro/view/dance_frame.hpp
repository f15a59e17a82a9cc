// How a page shows one dance: which limb each of its points belongs to (for the colours, under a
// joint map) and which way is up (a page's world is y-up, as the networks' is).
//
// Both come from the dancer's rig (motion/canonical_rig.hpp), as `enhance` builds it: the joint map
// (`auto` takes the preset that finds the most roles; End Site tips and synthesised joints count)
// and the up axis (`auto` detects it from the dance: feet to spine1, snapped to an axis). A
// skeleton no preset fits is still shown — one colour, and y-up unless `up` names its axis — so
// that every file the tools read can be looked at; a named map must fit.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "dancepro/motion/bvh.hpp"
#include "dancepro/view/dance_points.hpp"

namespace dancepro::view {

struct DanceFrame {
  std::vector<int> limbs;  // per point (limbs.hpp), empty when no joint map fits
  std::string up_axis = "y";  // the file's: x, y, z, -x, -y, -z
  bool up_detected = false;
  Eigen::Quaterniond to_y_up = Eigen::Quaterniond::Identity();  // file world → page world
};

// `skeleton`: auto, a preset or a MAP.yaml; `up`: auto, x, y, z, -x, -y, -z. Throws
// dancepro::Error(source, …) for a named map that does not fit, an up axis that cannot be told
// from the dance, and a bad `up`.
DanceFrame frame_dance(const motion::BvhFile& bvh, const DancePoints& points, const std::string& skeleton,
                       const std::string& up, const std::string& source);

// Turns every position by `to_y_up` (nothing to do for the identity).
void turn_y_up(DancePoints& points, const Eigen::Quaterniond& to_y_up);

}  // namespace dancepro::view
