#include "dancepro/eval/geometric_features.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

// The reference's time per frame, hard-coded for 120 fps data (DESIGN §6.5).
constexpr double kTau = 1.0 / 120;

// SMPL-24 joints in kSmplJointNames order, then the reference's special points.
enum Point : int {
  root, lhip, rhip, belly, lknee, rknee, spine, lankle, rankle, chest, ltoes, rtoes, neck,
  linshoulder, rinshoulder, head, lshoulder, rshoulder, lelbow, relbow, lwrist, rwrist, lhand, rhand,
  zero,          // (0, 0, 0)
  y_unit,        // (0, 1, 0)
  minus_y_unit,  // (0, −1, 0)
  y_min,         // (0, lowest joint height of the current frame, 0)
  kPointCount
};

enum class Relation { Move, NMove, Plane, NPlane, Angle, Fast };

// A threshold is factor × one of the SMPL template lengths below, or an angle range (degrees).
enum class Length { Humerus, ShoulderWidth, HipWidth, None };

struct Feature {
  Relation relation;
  std::array<Point, 4> points;
  double factor;  // threshold factor, or the lower angle bound
  Length length;
  double upper;   // the upper angle bound (Angle only)
};

constexpr Feature move(Point a, Point b, Point c, Point d, double f) { return {Relation::Move, {a, b, c, d}, f, Length::Humerus, 0}; }
constexpr Feature nmove(Point a, Point b, Point c, Point d, double f) { return {Relation::NMove, {a, b, c, d}, f, Length::Humerus, 0}; }
constexpr Feature plane(Point a, Point b, Point c, Point d, double f) { return {Relation::Plane, {a, b, c, d}, f, Length::Humerus, 0}; }
constexpr Feature nplane(Point a, Point b, Point c, Point d, double f, Length l = Length::Humerus) { return {Relation::NPlane, {a, b, c, d}, f, l, 0}; }
constexpr Feature angle(Point a, Point b, Point c, Point d, double lo, double hi) { return {Relation::Angle, {a, b, c, d}, lo, Length::None, hi}; }
constexpr Feature fast(Point a, double f) { return {Relation::Fast, {a, a, a, a}, f, Length::Humerus, 0}; }

// DESIGN §6.5's list, in the reference's order.
constexpr std::array<Feature, kGeometricFeatureCount> kFeatures = {{
    nmove(neck, rhip, lhip, rwrist, 1.8),
    nmove(neck, lhip, rhip, lwrist, 1.8),
    nplane(chest, neck, neck, rwrist, 0.2),
    nplane(chest, neck, neck, lwrist, 0.2),
    move(belly, chest, chest, rwrist, 1.8),
    move(belly, chest, chest, lwrist, 1.8),
    angle(relbow, rshoulder, relbow, rwrist, 0, 110),
    angle(lelbow, lshoulder, lelbow, lwrist, 0, 110),
    nplane(lshoulder, rshoulder, lwrist, rwrist, 2.5, Length::ShoulderWidth),
    move(lwrist, rwrist, rwrist, lwrist, 1.4),
    move(rwrist, root, lwrist, root, 1.4),
    move(lwrist, root, rwrist, root, 1.4),
    fast(rwrist, 2.5),
    fast(lwrist, 2.5),
    plane(root, lhip, ltoes, rankle, 0.38),
    plane(root, rhip, rtoes, lankle, 0.38),
    nplane(zero, y_unit, y_min, rankle, 1.2),
    nplane(zero, y_unit, y_min, lankle, 1.2),
    nplane(lhip, rhip, lankle, rankle, 2.1, Length::HipWidth),
    angle(rknee, rhip, rknee, rankle, 0, 110),
    angle(lknee, lhip, lknee, lankle, 0, 110),
    fast(rankle, 2.5),
    fast(lankle, 2.5),
    angle(neck, root, rshoulder, relbow, 25, 180),
    angle(neck, root, lshoulder, lelbow, 25, 180),
    angle(neck, root, rhip, rknee, 50, 180),
    angle(neck, root, lhip, lknee, 50, 180),
    plane(rankle, neck, lankle, root, 0.5),
    angle(neck, root, zero, y_unit, 70, 110),
    nplane(zero, minus_y_unit, y_min, rwrist, -1.2),
    nplane(zero, minus_y_unit, y_min, lwrist, -1.2),
    fast(root, 2.3),
}};

// The SMPL template joints the reference measures its lengths on (metres).
double template_length(Length length) {
  const Eigen::Vector3d left_shoulder(1.99113488e-01, 2.36807942e-01, -1.80702247e-02);
  const Eigen::Vector3d left_elbow(4.54445392e-01, 2.21158922e-01, -4.10167128e-02);
  const Eigen::Vector3d right_shoulder(-1.91692337e-01, 2.36928746e-01, -1.23055102e-02);
  const Eigen::Vector3d left_hip(5.64076714e-02, -3.23069185e-01, 1.09197125e-02);
  const Eigen::Vector3d right_hip(-6.24834076e-02, -3.31302464e-01, 1.50412619e-02);
  switch (length) {
    case Length::Humerus: return (left_shoulder - left_elbow).norm();          // 0.25684
    case Length::ShoulderWidth: return (left_shoulder - right_shoulder).norm();  // 0.39085
    case Length::HipWidth: return (left_hip - right_hip).norm();                 // 0.11925
    case Length::None: return 1.0;
  }
  return 1.0;
}

using Pose = std::array<Eigen::Vector3d, kPointCount>;

void load_pose(std::span<const Eigen::Vector3d> positions, std::size_t frame, int joint_count,
               const SmplJointMap& map, double scale, Pose& pose) {
  double lowest = 0;
  for (int i = 0; i < kSmplJointCount; ++i) {
    const std::size_t k = frame * static_cast<std::size_t>(joint_count) +
                          static_cast<std::size_t>(map.joint[static_cast<std::size_t>(i)]);
    pose[static_cast<std::size_t>(i)] = scale * positions[k];
    lowest = i == 0 ? pose[0].y() : std::min(lowest, pose[static_cast<std::size_t>(i)].y());
  }
  pose[zero] = Eigen::Vector3d::Zero();
  pose[y_unit] = Eigen::Vector3d::UnitY();
  pose[minus_y_unit] = -Eigen::Vector3d::UnitY();
  pose[y_min] = Eigen::Vector3d(0, lowest, 0);
}

// The reference's relations, with its operation order: NaN from a degenerate direction makes a
// relation false, as numpy's comparisons do. `threshold` is f.factor × its template length.
bool holds(const Feature& f, double threshold, const Pose& now, const Pose& before) {
  const Eigen::Vector3d& a = now[f.points[0]];
  const Eigen::Vector3d& b = now[f.points[1]];
  const Eigen::Vector3d& c = now[f.points[2]];
  const Eigen::Vector3d& d = now[f.points[3]];
  switch (f.relation) {
    case Relation::Move: {  // velocity of c relative to a, along a → b (d is unused)
      const Eigen::Vector3d velocity = (c - a) - (before[f.points[2]] - before[f.points[0]]);
      const Eigen::Vector3d direction = b - a;
      return velocity.dot(direction) / direction.norm() / kTau > threshold;
    }
    case Relation::NMove: {  // velocity of d relative to a, along the normal of (a, b, c)
      const Eigen::Vector3d velocity = (d - a) - (before[f.points[3]] - before[f.points[0]]);
      const Eigen::Vector3d normal = (c - a).cross(b - a);
      return velocity.dot(normal) / normal.norm() / kTau > threshold;
    }
    case Relation::Plane: {  // signed distance of d from the plane through a, b, c
      const Eigen::Vector3d normal = (c - a).cross(b - a);
      return normal.dot(d - a) / normal.norm() > threshold;
    }
    case Relation::NPlane: {  // signed distance of d from the plane through c with normal a → b
      const Eigen::Vector3d normal = b - a;
      return normal.dot(d - c) / normal.norm() > threshold;
    }
    case Relation::Angle: {
      const Eigen::Vector3d j = b - a;
      const Eigen::Vector3d k = d - c;
      const double degrees = std::acos(j.dot(k) / (j.norm() * k.norm())) * 180.0 / std::numbers::pi;
      return degrees > f.factor && degrees < f.upper;
    }
    case Relation::Fast:
      return (a - before[f.points[0]]).norm() / kTau > threshold;
  }
  return false;
}

}  // namespace

Eigen::VectorXd geometric_features(std::span<const Eigen::Vector3d> positions, int joint_count,
                                   const SmplJointMap& map, double metres_per_unit) {
  if (joint_count <= 0 || positions.size() % static_cast<std::size_t>(joint_count) != 0)
    throw Error("geometric features: " + std::to_string(positions.size()) +
                " positions are not whole frames of " + std::to_string(joint_count) + " joints");
  const std::size_t frames = positions.size() / static_cast<std::size_t>(joint_count);
  if (frames < 2) throw Error("geometric features: need at least 2 frames");
  for (const int j : map.joint)
    if (j < 0 || j >= joint_count)
      throw Error("geometric features: mapped joint " + std::to_string(j) + " outside " +
                  std::to_string(joint_count));
  if (!(metres_per_unit > 0)) throw Error("geometric features: scale must be positive");

  std::array<double, kGeometricFeatureCount> thresholds{};
  for (std::size_t i = 0; i < kFeatures.size(); ++i)
    thresholds[i] = kFeatures[i].factor * template_length(kFeatures[i].length);

  Eigen::VectorXd counts = Eigen::VectorXd::Zero(kGeometricFeatureCount);
  Pose before;
  Pose now;
  load_pose(positions, 0, joint_count, map, metres_per_unit, now);
  for (std::size_t t = 1; t < frames; ++t) {
    std::swap(before, now);
    load_pose(positions, t, joint_count, map, metres_per_unit, now);
    for (std::size_t i = 0; i < kFeatures.size(); ++i)
      if (holds(kFeatures[i], thresholds[i], now, before)) counts[static_cast<Eigen::Index>(i)] += 1;
  }
  return counts / static_cast<double>(frames - 1);
}

}  // namespace dancepro::eval
