// Foot contacts, locked spans and two-bone IK of the legs.
#include "dancepro/motion/foot_lock.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/rotations_from_directions.hpp"

namespace dancepro::motion {
namespace {

// DESIGN §5.6: the authors' contact threshold, a squared displacement of 0.05 per 60-fps frame of
// the AIST++ skeleton.
constexpr double kAistppContactSpeed = 0.22360679774997896 * 60;  // units per second
constexpr double kAistppContactHeight = 0.6;                       // units above the floor
constexpr int kBlendFrames = 5;
constexpr int kShortestSpan = 3;

struct Leg {
  int hip, knee, ankle, toe;  // canonical roles
};
constexpr Leg kLeft{1, 2, 3, 4};
constexpr Leg kRight{5, 6, 7, 8};

std::vector<bool> contacts_of(const std::vector<Eigen::Vector3d>& canonical_positions, int frames, const Leg& leg,
                              double floor, double speed_per_frame, double height) {
  std::vector<bool> on(static_cast<std::size_t>(frames), false);
  const auto at = [&](int t, int role) { return canonical_positions[static_cast<std::size_t>(t) * kCanonicalJointCount + role]; };
  for (int t = 0; t < frames; ++t) {
    const int a = std::max(t - 1, 0), b = std::min(t + 1, frames - 1);
    const double moved = (at(b, leg.ankle) - at(a, leg.ankle)).norm() / std::max(b - a, 1);
    // The foot's lowest point: the toe for a flat or tiptoe foot, the ankle on the heel.
    const double lowest = std::min(at(t, leg.ankle).y(), at(t, leg.toe).y());
    on[t] = moved < speed_per_frame && lowest - floor < height;
  }
  // Drop spans too short to hold.
  for (int t = 0; t < frames;) {
    if (!on[t]) { ++t; continue; }
    int end = t;
    while (end < frames && on[end]) ++end;
    if (end - t < kShortestSpan) std::fill(on.begin() + t, on.begin() + end, false);
    t = end;
  }
  return on;
}

double floor_height(const std::vector<Eigen::Vector3d>& p, int frames) {
  std::vector<double> lowest(static_cast<std::size_t>(frames));
  for (int t = 0; t < frames; ++t) {
    double low = INFINITY;
    for (const int role : {3, 4, 7, 8}) low = std::min(low, p[static_cast<std::size_t>(t) * kCanonicalJointCount + role].y());
    lowest[t] = low;
  }
  const auto k = static_cast<std::ptrdiff_t>(frames / 20);
  std::nth_element(lowest.begin(), lowest.begin() + k, lowest.end());
  return lowest[static_cast<std::size_t>(k)];
}

// Ankle targets: each span at its mean position, blended in and out.
std::vector<Eigen::Vector3d> ankle_targets(const std::vector<Eigen::Vector3d>& p, int frames, const Leg& leg,
                                           const std::vector<bool>& on) {
  std::vector<Eigen::Vector3d> target(static_cast<std::size_t>(frames));
  std::vector<double> weight(static_cast<std::size_t>(frames), 0);
  for (int t = 0; t < frames; ++t) target[t] = p[static_cast<std::size_t>(t) * kCanonicalJointCount + leg.ankle];
  std::vector<Eigen::Vector3d> original = target;
  for (int t = 0; t < frames;) {
    if (!on[t]) { ++t; continue; }
    int end = t;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    while (end < frames && on[end]) mean += original[end++];
    mean /= end - t;
    for (int u = std::max(0, t - kBlendFrames); u < std::min(frames, end + kBlendFrames); ++u) {
      const int distance = u < t ? t - u : u >= end ? u - end + 1 : 0;
      const double x = static_cast<double>(distance) / (kBlendFrames + 1);
      const double w = 2 * x * x * x - 3 * x * x + 1;  // 1 inside the span, → 0 at the blend's edge
      if (w <= weight[u]) continue;
      weight[u] = w;
      target[u] = (1 - w) * original[u] + w * mean;
    }
    t = end;
  }
  return target;
}

// The knee for an ankle at `target`, with thigh and shin lengths kept, in the plane of hip, old
// knee and target.
Eigen::Vector3d two_bone_knee(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee, const Eigen::Vector3d& ankle,
                              const Eigen::Vector3d& target) {
  const double thigh = (knee - hip).norm(), shin = (ankle - knee).norm();
  Eigen::Vector3d reach = target - hip;
  const double d = std::clamp(reach.norm(), 1e-9, thigh + shin - 1e-9);
  reach.normalize();
  // Distance along the reach to the knee's foot point, and the knee's height off that line.
  const double along = (thigh * thigh - shin * shin + d * d) / (2 * d);
  const double off = std::sqrt(std::max(0.0, thigh * thigh - along * along));
  Eigen::Vector3d side = (knee - hip) - (knee - hip).dot(reach) * reach;
  if (side.norm() < 1e-9) side = reach.unitOrthogonal();
  return hip + along * reach + off * side.normalized();
}

}  // namespace

FootContacts foot_contacts(const Motion& motion, const CanonicalJoints& canonical, double scale) {
  const std::vector<Eigen::Vector3d> p =
      select_canonical(global_positions(motion), motion.joint_count(), canonical);
  const double floor = floor_height(p, motion.frames);
  const double speed = kAistppContactSpeed * scale / motion.fps;
  const double height = kAistppContactHeight * scale;
  return {contacts_of(p, motion.frames, kLeft, floor, speed, height), contacts_of(p, motion.frames, kRight, floor, speed, height)};
}

Motion lock_feet(const Motion& motion, const CanonicalJoints& canonical, double scale, std::span<const int> pass_through) {
  if (motion.frames < 1) return motion;
  std::vector<Eigen::Vector3d> p = select_canonical(global_positions(motion), motion.joint_count(), canonical);
  const FootContacts contacts = foot_contacts(motion, canonical, scale);
  for (const auto& [leg, on] : {std::pair{kLeft, &contacts.left}, std::pair{kRight, &contacts.right}}) {
    const std::vector<Eigen::Vector3d> target = ankle_targets(p, motion.frames, leg, *on);
    for (int t = 0; t < motion.frames; ++t) {
      Eigen::Vector3d* frame = p.data() + static_cast<std::size_t>(t) * kCanonicalJointCount;
      const Eigen::Vector3d knee = two_bone_knee(frame[leg.hip], frame[leg.knee], frame[leg.ankle], target[t]);
      // Where the leg can reach: the ankle at the end of the shin, towards the target.
      const Eigen::Vector3d ankle = knee + (target[t] - knee).normalized() * (frame[leg.ankle] - frame[leg.knee]).norm();
      const Eigen::Vector3d moved = ankle - frame[leg.ankle];
      frame[leg.knee] = knee;
      frame[leg.ankle] = ankle;
      frame[leg.toe] += moved;
    }
  }
  return rotations_from_positions(motion, canonical, p, pass_through);
}

}  // namespace dancepro::motion
