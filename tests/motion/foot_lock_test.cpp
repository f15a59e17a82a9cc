// Foot-skate cleanup on a real dance: feet on their contacts stand still, legs keep their lengths,
// the rest of the body is untouched.
#include "dancepro/motion/foot_lock.hpp"

#include <gtest/gtest.h>

#include "dancepro/motion/canonical_rig.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "support/dancer_files.hpp"

namespace dancepro::motion {
namespace {

struct Dance {
  CanonicalRig rig;
  Motion motion;
};

const Dance& dance() {
  static const Dance d = [] {
    const BvhFile file = read_bvh(test::val_dance(1).bvh);
    Dance out;
    out.rig = make_rig(skeleton_from_bvh(file), {}, "dance");
    out.motion = to_rig_motion(out.rig, motion_from_bvh(file));
    return out;
  }();
  return d;
}

Eigen::Vector3d at(const std::vector<Eigen::Vector3d>& p, int frame, int joint, int joints) {
  return p[static_cast<std::size_t>(frame) * joints + joint];
}

TEST(FootLock, ADanceHasContactsOnBothFeet) {
  const FootContacts c = foot_contacts(dance().motion, dance().rig.canonical, 1.0);
  ASSERT_EQ(c.left.size(), static_cast<std::size_t>(dance().motion.frames));
  EXPECT_GT(std::count(c.left.begin(), c.left.end(), true), 20);
  EXPECT_GT(std::count(c.right.begin(), c.right.end(), true), 20);
  // A skeleton ten times larger with the same thresholds in its units finds the same contacts.
  Motion larger = dance().motion;
  for (auto& o : larger.skeleton.offsets) o *= 10;
  for (auto& r : larger.root_positions) r *= 10;
  const FootContacts scaled = foot_contacts(larger, dance().rig.canonical, 10.0);
  EXPECT_EQ(scaled.left, c.left);
  EXPECT_EQ(scaled.right, c.right);
}

TEST(FootLock, LockedFeetStandStillAndEverythingElseStays) {
  const Motion& in = dance().motion;
  const CanonicalJoints& canonical = dance().rig.canonical;
  const FootContacts c = foot_contacts(in, canonical, 1.0);
  const Motion out = lock_feet(in, canonical, 1.0);
  const int n = in.joint_count();
  const auto p_in = global_positions(in), p_out = global_positions(out);
  const int ankle = canonical[3];
  // Over a contact span the ankle moves less after than before (it is held at the span's mean,
  // wherever the leg reaches it).
  double before = 0, after = 0;
  for (int t = 1; t < in.frames; ++t) {
    if (!c.left[t] || !c.left[t - 1]) continue;
    before += (at(p_in, t, ankle, n) - at(p_in, t - 1, ankle, n)).norm();
    after += (at(p_out, t, ankle, n) - at(p_out, t - 1, ankle, n)).norm();
  }
  EXPECT_LT(after, 0.2 * before);
  // Bones keep their lengths (rotations only), and the upper body is where it was.
  const int knee = canonical[2];
  const double shin = (at(p_in, 0, ankle, n) - at(p_in, 0, knee, n)).norm();
  for (int t = 0; t < in.frames; ++t) {
    ASSERT_NEAR((at(p_out, t, ankle, n) - at(p_out, t, knee, n)).norm(), shin, 1e-9);
    for (const int role : {10, 12, 15, 19}) ASSERT_LT((at(p_out, t, canonical[role], n) - at(p_in, t, canonical[role], n)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace dancepro::motion
