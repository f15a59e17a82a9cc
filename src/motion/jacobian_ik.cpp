// The authors' damped Jacobian IK, solved per iteration by dynamic programming over the tree.
#include "dancepro/motion/jacobian_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "dancepro/io/error.hpp"
#include "dancepro/io/parallel_for.hpp"
#include "dancepro/motion/rotations.hpp"

namespace dancepro::motion {
namespace {

constexpr double kPi = std::numbers::pi;

// The authors' `Quaternions.euler('xyz')` (DESIGN §5.1), on the normalised quaternion.
Eigen::Vector3d xyz_angles(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return {std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
          std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0)),
          std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
}

// `angle` + 2πn in [−π, π]. Updates are small, so the loop rarely runs more than once.
double wrapped(double angle) {
  while (angle > kPi) angle -= 2 * kPi;
  while (angle < -kPi) angle += 2 * kPi;
  return angle;
}

// The angles that the authors' next decomposition would return for R_z R_y R_x(θ): θy into
// [−π/2, π/2] via the second solution (θx + π, π − θy, θz + π), θx and θz into [−π, π]. Their
// code decomposes the quaternion anew every iteration; this gives the same angles without the
// round trip (and leaves the rotation unchanged).
void wrap_like_decomposition(Eigen::Vector3d& theta) {
  theta.y() = wrapped(theta.y());
  if (theta.y() > kPi / 2 || theta.y() < -kPi / 2) {
    theta.y() = (theta.y() > 0 ? kPi : -kPi) - theta.y();
    theta.x() += kPi;
    theta.z() += kPi;
  }
  theta.x() = wrapped(theta.x());
  theta.z() = wrapped(theta.z());
}

// The linearised problem of one iteration, min |J Δθ − e|² + λ²|Δθ|², is solved by dynamic
// programming over the tree instead of through JᵀJ. A small rotation of joint a by ω_a = E_a Δθ_a
// moves every strict descendant k by ω_a × (p_k − p_a): all the ancestors of a joint j together
// move its subtree rigidly, by a twist ξ = (ω, v) at p_j (a point x moves by ω × (x − p_j) + v).
// The best cost of j's subtree — its targets, its own angles and those below — is a quadratic
// in that twist,
//   Φ_j(ξ) = ωᵀ A ω + 2 ωᵀ B v + vᵀ C v − 2 (αᵀ ω + βᵀ v) + const,
// and the tree gives it bottom-up: joint j's own target adds |v − e_j|²; each child c adds its
// Φ_c after moving the twist from p_j to p_c (v_c = v + ω × (p_c − p_j)); then j's angles are
// minimised out (ω → ω + E_j Δθ_j). Top-down, each joint's Δθ_j follows from the twist its
// ancestors give it. Both passes are O(joints): there is no JᵀJ, no fill-in, and no cost in the
// depth of the tree. The minimiser is the same Δθ as (JᵀJ + λ²I)⁻¹ Jᵀ e.
struct SubtreeCost {
  Eigen::Matrix3d a, b, c;
  Eigen::Vector3d alpha, beta;
};

// The skeleton's tree as the solver walks it, and the scratch of one solve. Built once per
// skeleton and reused for every frame, so an iteration allocates nothing.
struct IkWorkspace {
  explicit IkWorkspace(const Skeleton& skeleton);

  const Skeleton& skeleton;
  int n = 0;
  std::vector<char> moves;  // j has a child: its three angles move some target

  // Per joint, rebuilt every iteration.
  std::vector<Eigen::Vector3d> theta, position, delta;
  std::vector<Eigen::Matrix3d> global, axes;  // G_j; E_j = [e_x e_y e_z] in the world
  std::vector<SubtreeCost> cost;              // Φ_j, accumulated from the children up
  // What the top-down pass needs of joint j's elimination: Δθ_j = D⁻¹ (g − Gᵀ ξ).
  std::vector<Eigen::Matrix3d> inverse_d, g_omega, g_v;  // D⁻¹ and G = [A E; Bᵀ E]
  std::vector<Eigen::Vector3d> gradient;                 // g = Eᵀ α
  std::vector<Eigen::Vector3d> twist_omega, twist_v;     // ξ of each joint, top-down
};

IkWorkspace::IkWorkspace(const Skeleton& s) : skeleton(s), n(s.joint_count()) {
  const auto size = static_cast<std::size_t>(n);
  moves.assign(size, 0);
  for (int j = 0; j < n; ++j) {
    if (s.parents[j] >= 0) moves[s.parents[j]] = 1;
  }
  for (auto* v : {&theta, &position, &delta, &gradient, &twist_omega, &twist_v}) v->resize(size);
  for (auto* m : {&global, &axes, &inverse_d, &g_omega, &g_v}) m->resize(size);
  cost.resize(size);
}

// Step 1–2 of DESIGN §5.1: FK from θ (root at `root`), and the world axis of each angle.
void forward(IkWorkspace& w, const Eigen::Vector3d& root) {
  for (int j = 0; j < w.n; ++j) {
    const int parent = w.skeleton.parents[j];
    if (parent < 0) {
      w.position[j] = root;
    } else {
      w.position[j] = w.position[parent] + w.global[parent] * w.skeleton.offsets[j];
    }
    if (!w.moves[j]) continue;  // no child: its rotation moves nothing
    const Eigen::Vector3d& t = w.theta[j];
    const double cx = std::cos(t.x()), sx = std::sin(t.x());
    const double cy = std::cos(t.y()), sy = std::sin(t.y());
    const double cz = std::cos(t.z()), sz = std::sin(t.z());
    Eigen::Matrix3d local;  // R_z R_y R_x
    // clang-format off
    local << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,
             sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,
             -sy, cy * sx, cy * cx;
    // clang-format on
    Eigen::Matrix3d axes;  // R_z R_y x̂, R_z ŷ, ẑ in the parent's frame
    // clang-format off
    axes << cz * cy, -sz, 0,
            sz * cy,  cz, 0,
            -sy,       0, 1;
    // clang-format on
    if (parent < 0) {
      w.global[j] = local;
      w.axes[j] = axes;
    } else {
      w.global[j].noalias() = w.global[parent] * local;
      w.axes[j].noalias() = w.global[parent] * axes;
    }
  }
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  // clang-format off
  m <<     0, -r.z(),  r.y(),
       r.z(),      0, -r.x(),
      -r.y(),  r.x(),      0;
  // clang-format on
  return m;
}

// Adds Φ_child, a function of the twist at p_child, to `parent` as a function of the twist at
// p_parent: ξ_child = X ξ with X = [I 0; S I], S = −[r]×, r = p_child − p_parent, so the
// quadratic becomes Xᵀ M X: A + BS + (BS)ᵀ + SᵀCS, B + SᵀC, C; and α + Sᵀβ, β.
void add_moved(SubtreeCost& parent, const SubtreeCost& child, const Eigen::Vector3d& r) {
  parent.c += child.c;
  parent.beta += child.beta;
  parent.a += child.a;
  parent.b += child.b;
  parent.alpha += child.alpha;
  if (r.isZero(0)) return;                     // a zero-length bone (AIST++'s LHipJoint, Neck, …)
  const Eigen::Matrix3d st = cross_matrix(r);  // Sᵀ = [r]×
  const Eigen::Matrix3d st_c = st * child.c;
  const Eigen::Matrix3d b_s = -child.b * st;
  parent.a.noalias() += b_s + b_s.transpose() - st_c * st;
  parent.b += st_c;
  parent.alpha.noalias() += st * child.beta;
}

// Step 3–4: solves min |J Δθ − e|² + λ²|Δθ|² into w.delta (see SubtreeCost).
void solve_step(IkWorkspace& w, std::span<const Eigen::Vector3d> targets, double lambda_squared) {
  for (int j = 0; j < w.n; ++j) {  // each joint's own target: |v − e_j|²
    SubtreeCost& cost = w.cost[j];
    cost.a.setZero();
    cost.b.setZero();
    cost.c.setIdentity();
    cost.alpha.setZero();
    cost.beta = targets[j] - w.position[j];
  }
  for (int j = w.n - 1; j >= 0; --j) {  // children before parents
    SubtreeCost& cost = w.cost[j];
    if (w.moves[j]) {
      // Minimise over Δθ_j with ω → ω + E Δθ_j: D = λ²I + Eᵀ A E, G = M [E; 0].
      const Eigen::Matrix3d& e = w.axes[j];
      w.g_omega[j].noalias() = cost.a * e;
      w.g_v[j].noalias() = cost.b.transpose() * e;
      Eigen::Matrix3d d = e.transpose() * w.g_omega[j];
      d.diagonal().array() += lambda_squared;
      w.inverse_d[j] = d.inverse();
      w.gradient[j].noalias() = e.transpose() * cost.alpha;
      // Φ_j = M − G D⁻¹ Gᵀ, linear term − G D⁻¹ g.
      const Eigen::Matrix3d k_omega = w.g_omega[j] * w.inverse_d[j];
      const Eigen::Matrix3d k_v = w.g_v[j] * w.inverse_d[j];
      cost.a.noalias() -= k_omega * w.g_omega[j].transpose();
      cost.b.noalias() -= k_omega * w.g_v[j].transpose();
      cost.c.noalias() -= k_v * w.g_v[j].transpose();
      cost.alpha.noalias() -= k_omega * w.gradient[j];
      cost.beta.noalias() -= k_v * w.gradient[j];
    }
    const int parent = w.skeleton.parents[j];
    if (parent >= 0) add_moved(w.cost[parent], cost, w.position[j] - w.position[parent]);
  }
  for (int j = 0; j < w.n; ++j) {  // parents before children
    const int parent = w.skeleton.parents[j];
    Eigen::Vector3d omega = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();  // root: fixed
    if (parent >= 0) {
      omega = w.twist_omega[parent];
      v = w.twist_v[parent] + omega.cross(w.position[j] - w.position[parent]);
    }
    if (w.moves[j]) {
      w.delta[j].noalias() = w.inverse_d[j] * (w.gradient[j] - w.g_omega[j].transpose() * omega -
                                               w.g_v[j].transpose() * v);
      omega.noalias() += w.axes[j] * w.delta[j];
    } else {
      w.delta[j].setZero();
    }
    w.twist_omega[j] = omega;
    w.twist_v[j] = v;
  }
}

void solve_frame(IkWorkspace& w, std::span<const Eigen::Vector3d> targets,
                 const Eigen::Vector3d& root, std::span<Eigen::Quaterniond> rotations,
                 const JacobianIkSettings& settings) {
  if (settings.iterations <= 0) return;
  const double lambda = settings.damping / (1.0 + 0.001);  // DESIGN §5.1: weights 1
  for (int j = 0; j < w.n; ++j) w.theta[j] = xyz_angles(rotations[j]);
  for (int iteration = 0; iteration < settings.iterations; ++iteration) {
    if (iteration > 0) {
      for (int j = 0; j < w.n; ++j) wrap_like_decomposition(w.theta[j]);
    }
    forward(w, root);
    solve_step(w, targets, lambda * lambda);
    for (int j = 0; j < w.n; ++j) w.theta[j] += w.delta[j];
  }
  // The authors' from_euler(order='xyz', world=True): q_z ⊗ q_y ⊗ q_x, for every joint.
  for (int j = 0; j < w.n; ++j) {
    rotations[j] = quaternion_from_euler(w.theta[j].reverse(), EulerOrder::ZYX);
  }
}

void check_settings(const JacobianIkSettings& settings) {
  if (settings.iterations < 0 || !(settings.damping >= 0)) {
    throw Error("Jacobian IK: iterations must be >= 0 and damping >= 0, got " +
                std::to_string(settings.iterations) + " and " + std::to_string(settings.damping));
  }
}

}  // namespace

void jacobian_ik_frame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> targets,
                       const Eigen::Vector3d& root_position,
                       std::span<Eigen::Quaterniond> rotations,
                       const JacobianIkSettings& settings) {
  check_settings(settings);
  IkWorkspace workspace(skeleton);
  solve_frame(workspace, targets, root_position, rotations, settings);
}

Motion jacobian_ik(const Motion& initial, std::span<const Eigen::Vector3d> targets,
                   const JacobianIkSettings& settings, int threads) {
  check_settings(settings);
  const auto joints = static_cast<std::size_t>(initial.joint_count());
  if (targets.size() != static_cast<std::size_t>(initial.frames) * joints) {
    throw Error("Jacobian IK: " + std::to_string(targets.size()) + " targets for " +
                std::to_string(initial.frames) + " frames of " + std::to_string(joints) +
                " joints");
  }
  Motion out = initial;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  io::parallel_for_with(
      static_cast<std::size_t>(initial.frames), threads, [&] { return IkWorkspace(initial.skeleton); },
      [&](IkWorkspace& workspace, std::size_t frame) {
        const int t = static_cast<int>(frame);
        solve_frame(workspace, targets.subspan(t * joints, joints), initial.root_positions[t], out.frame(t), settings);
      });
  return out;
}

}  // namespace dancepro::motion
