#include "dancepro/motion/jacobian_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/rotations.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

// DESIGN §5.3 step 5, the authors' position blend: the targets the augmentation hands the IK.
// `weights` has one S per joint (27); limb bones lean toward −y, spine bones toward +y.
std::vector<Eigen::Vector3d> blended_targets(const Skeleton& skeleton,
                                             std::span<const Eigen::Vector3d> x,
                                             std::span<const double> weights) {
  const std::vector<int> limb = {3, 4, 5, 8, 9, 10, 19, 20, 21, 24, 25, 26};
  const std::vector<int> spine = {12, 13, 15, 16};
  std::vector<Eigen::Vector3d> y(x.begin(), x.end());
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[j];
    const Eigen::Vector3d e = x[j] - x[parent];
    const double length = e.norm();
    const bool is_limb = std::find(limb.begin(), limb.end(), j) != limb.end();
    const bool is_spine = std::find(spine.begin(), spine.end(), j) != spine.end();
    if (is_limb || is_spine) {
      const Eigen::Vector3d up(0, is_limb ? -1 : 1, 0);
      y[j] = y[parent] + length * (weights[j] * e + (1 - weights[j]) * length * up).normalized();
    } else {
      y[j] = y[parent] + e;
    }
  }
  return y;
}

// The authors' solver as written (Holden's JacobianInverseKinematics, translate = False): the
// quaternions decomposed anew every iteration, the full 81 × 81 Jacobian, an LU solve.
void dense_authors_ik(const Skeleton& skeleton, std::span<const Eigen::Vector3d> targets,
                      const Eigen::Vector3d& root, std::span<Eigen::Quaterniond> q, int iterations,
                      double damping) {
  const int n = skeleton.joint_count();
  auto is_strict_descendant = [&](int k, int j) {
    for (int a = skeleton.parents[k]; a >= 0; a = skeleton.parents[a]) {
      if (a == j) return true;
    }
    return false;
  };
  for (int iteration = 0; iteration < iterations; ++iteration) {
    std::vector<Eigen::Vector3d> x(n), p(n);
    std::vector<Eigen::Matrix3d> g(n);
    for (int j = 0; j < n; ++j) {
      const Eigen::Quaterniond u = q[j].normalized();
      x[j] = {
          std::atan2(2 * (u.w() * u.x() + u.y() * u.z()), 1 - 2 * (u.x() * u.x() + u.y() * u.y())),
          std::asin(std::clamp(2 * (u.w() * u.y() - u.z() * u.x()), -1.0, 1.0)),
          std::atan2(2 * (u.w() * u.z() + u.x() * u.y()), 1 - 2 * (u.y() * u.y() + u.z() * u.z()))};
      const int parent = skeleton.parents[j];
      const Eigen::Matrix3d r = q[j].toRotationMatrix();
      g[j] = parent < 0 ? r : Eigen::Matrix3d(g[parent] * r);
      p[j] = parent < 0 ? root : Eigen::Vector3d(p[parent] + g[parent] * skeleton.offsets[j]);
    }
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (int j = 0; j < n; ++j) {
      const int parent = skeleton.parents[j];
      const Eigen::Matrix3d gp = parent < 0 ? Eigen::Matrix3d::Identity() : g[parent];
      const Eigen::Matrix3d rz =
          Eigen::AngleAxisd(x[j].z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3d ry =
          Eigen::AngleAxisd(x[j].y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
      const Eigen::Vector3d axes[3] = {gp * rz * ry * Eigen::Vector3d::UnitX(),
                                       gp * rz * Eigen::Vector3d::UnitY(),
                                       gp * Eigen::Vector3d::UnitZ()};
      for (int k = 0; k < n; ++k) {
        if (!is_strict_descendant(k, j)) continue;
        for (int a = 0; a < 3; ++a)
          jacobian.block<3, 1>(3 * k, 3 * j + a) = axes[a].cross(p[k] - p[j]);
      }
    }
    Eigen::VectorXd error(3 * n);
    for (int k = 0; k < n; ++k) error.segment<3>(3 * k) = targets[k] - p[k];
    const double lambda = damping * (1.0 / (1.0 + 0.001));
    const Eigen::MatrixXd normal =
        jacobian.transpose() * jacobian + lambda * lambda * Eigen::MatrixXd::Identity(3 * n, 3 * n);
    const Eigen::VectorXd delta = normal.partialPivLu().solve(jacobian.transpose() * error);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d t = x[j] + delta.segment<3>(3 * j);
      q[j] = Eigen::AngleAxisd(t.z(), Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(t.y(), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(t.x(), Eigen::Vector3d::UnitX());
    }
  }
}

// Random augmentation weights in the authors' two clusters (DESIGN §5.3 step 4).
std::vector<double> random_weights(std::mt19937& rng) {
  std::uniform_real_distribution<double> z(-3, 3);
  const double sign = z(rng) < 0 ? -1 : 1;
  std::vector<double> s(27);
  for (double& w : s) w = 1.3 + sign * 1.1 * std::abs(std::tanh(z(rng)));
  return s;
}

TEST(JacobianIk, EqualsTheAuthorsDenseSolveSignIncluded) {
  const Motion motion = test::load_motion(test::first_shared_dance());
  const auto positions = global_positions(motion);
  std::mt19937 rng(21);
  const int n = motion.joint_count();
  for (int t = 0; t < motion.frames; t += 37) {
    const auto targets = blended_targets(motion.skeleton, std::span(positions).subspan(t * n, n),
                                         random_weights(rng));
    std::vector<Eigen::Quaterniond> fast(motion.frame(t).begin(), motion.frame(t).end());
    std::vector<Eigen::Quaterniond> dense = fast;
    jacobian_ik_frame(motion.skeleton, targets, motion.root_positions[t], fast);
    dense_authors_ik(motion.skeleton, targets, motion.root_positions[t], dense, 20, 4.0);
    // Tolerance: both run 20 damped least-squares steps on the same Jacobian, solved two ways;
    // each step's solution differs by at most the damped system's condition, 1 + (reach/λ)²
    // (the Jacobian's largest singular value is about the reach, 44 units; λ ≈ 4), times γ of
    // its 3 · 27 unknowns, at angles ≤ π; the 20 steps add up.
    const double tolerance = 20 * (1 + (test::kAistppReach / 4.0) * (test::kAistppReach / 4.0)) *
                             dancepro::test::gamma_n(3 * 27, dancepro::test::kFloat64Roundoff) * 3.14159;
    for (int j = 0; j < n; ++j) {
      EXPECT_LT((fast[j].coeffs() - dense[j].coeffs()).norm(), tolerance)
          << "frame " << t << " joint " << j;
    }
  }
}

TEST(JacobianIk, ReproducesTheAuthorsAmateurDances) {
  // ../shared/data/amateur_val was made by the authors' own generator; its manifest gives the
  // spatial weights at the key points. Frames 0 and T−1 are key points that the temporal warp
  // copies unchanged, so there the amateur BVH holds the authors' IK output itself (written as
  // Euler degrees with 4 decimals).
  const auto amateur_dir = test::output_dir("amateur_val");
  ASSERT_EQ(test::run_command("tar -xJf '" +
                              (test::shared_dir() / "data/amateur_val/bvh.tar.xz").string() +
                              "' -C '" + amateur_dir.string() + "'"),
            0);
  const auto manifest_path = test::shared_dir() / "data/amateur_val/manifest.json";
  const auto manifest = nlohmann::json::parse(std::ifstream(manifest_path));
  double worst_angle = 0, worst_position = 0;
  for (const auto& item : manifest["items"]) {
    SCOPED_TRACE(item["name"].get<std::string>());
    const Motion professional = test::load_motion(test::shared_dir() / "data/amateur_val" /
                                                  item["professional_bvh"].get<std::string>());
    const Motion amateur = test::load_motion(amateur_dir / item["bvh"].get<std::string>());
    const auto positions = global_positions(professional);
    const auto& weights = item["keypoint_weights"];
    const int n = professional.joint_count();
    for (const auto& [t, key] :
         {std::pair{0, std::size_t{0}}, std::pair{professional.frames - 1, weights.size() - 1}}) {
      const auto s = weights[key].get<std::vector<double>>();
      const auto targets =
          blended_targets(professional.skeleton, std::span(positions).subspan(t * n, n), s);
      std::vector<Eigen::Quaterniond> ours(professional.frame(t).begin(),
                                           professional.frame(t).end());
      jacobian_ik_frame(professional.skeleton, targets, professional.root_positions[t], ours);
      std::vector<Eigen::Vector3d> our_positions(n), their_positions(n);
      forward_kinematics(professional.skeleton, ours, professional.root_positions[t],
                         our_positions);
      forward_kinematics(amateur.skeleton, amateur.frame(t), amateur.root_positions[t],
                         their_positions);
      for (int j = 0; j < n; ++j) {
        worst_angle = std::max(worst_angle, test::rotation_angle(ours[j], amateur.rotation(t, j)));
      }
      worst_position = std::max(worst_position, test::max_distance(our_positions, their_positions));
    }
  }
  // Tolerances from the data's precision, not rounding: 4 printed decimals of a degree are
  // ±8.7e-7 rad per channel, so ≤ 3 · 8.7e-7 = 2.6e-6 rad per joint; with the authors' own
  // float64 IK summing in another order (far below that), 5e-6. The amateur README finds
  // 1.02e-4 units between the authors' own arrays and their read-back BVHs; positions add the
  // angles' 2.6e-6 rad times the 44-unit reach (1.1e-4): 3e-4 covers both.
  RecordProperty("worst_angle_rad", std::to_string(worst_angle));
  RecordProperty("worst_position", std::to_string(worst_position));
  EXPECT_LT(worst_angle, 5e-6);
  EXPECT_LT(worst_position, 3e-4);
}

TEST(JacobianIk, KeepsTheRootPositionAndMovesTowardTheTargets) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 40);
  const auto positions = global_positions(motion);
  std::mt19937 rng(8);
  std::vector<Eigen::Vector3d> targets;
  for (int t = 0; t < motion.frames; ++t) {
    const auto y = blended_targets(motion.skeleton, std::span(positions).subspan(t * 27, 27),
                                   random_weights(rng));
    targets.insert(targets.end(), y.begin(), y.end());
  }
  const Motion solved = jacobian_ik(motion, targets, {50, 4.0});
  EXPECT_EQ(solved.root_positions, motion.root_positions);
  const auto reached = global_positions(solved);
  for (int t = 0; t < motion.frames; ++t) {
    EXPECT_EQ(reached[t * 27], motion.root_positions[t]);
    const auto before = test::max_distance(std::span(positions).subspan(t * 27, 27),
                                           std::span(targets).subspan(t * 27, 27));
    const auto after = test::max_distance(std::span(reached).subspan(t * 27, 27),
                                          std::span(targets).subspan(t * 27, 27));
    EXPECT_LT(after, 0.2 * before) << "frame " << t;
  }
}

TEST(JacobianIk, EndJointsKeepTheirRotations) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 5);
  std::vector<Eigen::Vector3d> targets = global_positions(motion);
  for (auto& p : targets) p += Eigen::Vector3d(0.3, -0.2, 0.1);
  const Motion solved = jacobian_ik(motion, targets);
  for (int t = 0; t < motion.frames; ++t) {
    for (const int j : {5, 10, 16, 21, 26}) {
      // Exact in fact: the IK never touches a joint that aims nothing; one normalisation at most.
      EXPECT_LT(test::rotation_angle(solved.rotation(t, j), motion.rotation(t, j)), test::angle_tolerance(1));
    }
    EXPECT_GT(test::rotation_angle(solved.rotation(t, 0), motion.rotation(t, 0)), 1e-6);
  }
}

TEST(JacobianIk, ZeroIterationsChangeNothing) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 3);
  const std::vector<Eigen::Vector3d> targets(3 * 27, Eigen::Vector3d::Zero());
  const Motion solved = jacobian_ik(motion, targets, {0, 4.0});
  EXPECT_EQ(solved.rotations, motion.rotations);
}

TEST(JacobianIk, ResultDoesNotDependOnTheThreadCount) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 30);
  std::vector<Eigen::Vector3d> targets = global_positions(motion);
  for (std::size_t i = 0; i < targets.size(); ++i)
    targets[i].y() += 0.01 * static_cast<double>(i % 7);
  const Motion one = jacobian_ik(motion, targets, {}, 1);
  const Motion three = jacobian_ik(motion, targets, {}, 3);
  EXPECT_EQ(one.rotations, three.rotations);
}

TEST(JacobianIk, RejectsBadShapesAndSettings) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 3);
  const std::vector<Eigen::Vector3d> targets(3 * 27 - 1);
  EXPECT_THROW(jacobian_ik(motion, targets), Error);
  const std::vector<Eigen::Vector3d> right(3 * 27);
  EXPECT_THROW(jacobian_ik(motion, right, {-1, 4.0}), Error);
  EXPECT_THROW(jacobian_ik(motion, right, {20, -1.0}), Error);
}

}  // namespace
}  // namespace dancepro::motion
