// Comparisons of two BvhFiles for the reader, writer and round-trip tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dancepro/motion/bvh.hpp"

namespace dancepro::test {

// Same joints (names, parents, offsets, channel orders, End Sites) and the same frame layout.
inline ::testing::AssertionResult same_hierarchy(const motion::BvhFile& a, const motion::BvhFile& b) {
  if (a.joints.size() != b.joints.size())
    return ::testing::AssertionFailure() << a.joints.size() << " vs " << b.joints.size() << " joints";
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const motion::BvhJoint& x = a.joints[j];
    const motion::BvhJoint& y = b.joints[j];
    if (x.name != y.name || x.parent != y.parent || x.offset != y.offset ||
        x.channels != y.channels || x.end_site.has_value() != y.end_site.has_value() ||
        (x.end_site && *x.end_site != *y.end_site))
      return ::testing::AssertionFailure() << "joint " << j << " ('" << x.name << "') differs";
  }
  if (a.frame_time != b.frame_time)
    return ::testing::AssertionFailure() << "Frame Time " << a.frame_time << " vs " << b.frame_time;
  if (a.frame_count != b.frame_count || a.values.size() != b.values.size())
    return ::testing::AssertionFailure() << a.frame_count << " vs " << b.frame_count << " frames";
  return ::testing::AssertionSuccess();
}

// The largest absolute difference between the MOTION values (the files must have one layout).
inline double max_value_difference(const motion::BvhFile& a, const motion::BvhFile& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
  return worst;
}

}  // namespace dancepro::test
