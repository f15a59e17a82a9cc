// The kinematics jobs of the motion module on one dance, each repeated, timed inside the process
// (the job alone) and, by bench/RESULTS.md's whole-process runs, against the `read` job as the
// baseline that does everything but the job.
//
//   bench_kinematics JOB FILE.bvh [--repeat N] [--threads N]
//
//   read          parse the BVH and build the Motion (the baseline of the others)
//   fk            global positions of every frame and joint (DESIGN §7: the authors' numpy
//                 forward_rotations takes 57.5 ms for 2,878 frames × 27 joints)
//   directions    bone directions → rotations, analytic (rotations_from_directions)
//   ik            the authors' Jacobian IK, 20 iterations, damping 4, against the targets of
//                 the augmentation's position blend with fixed weights (DESIGN §5.3 steps 5–6;
//                 augment::blend_positions)
//
// Prints min / median / max of the job's own wall and CPU time over the repeats (the CPU time
// is what a shared machine does not distort), and for `ik` the same per frame.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

#include "dancepro/augment/spatial_disturbance.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/jacobian_ik.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/motion/rotations_from_directions.hpp"

namespace {

using dancepro::motion::Motion;

// The augmentation's position blend (DESIGN §5.3 step 5, augment/spatial_disturbance.hpp) on
// every frame, with fixed weights in the two clusters of the authors' draws: 0.3 and 2.2,
// alternating by joint.
std::vector<Eigen::Vector3d> blended_targets(const Motion& motion) {
  namespace augment = dancepro::augment;
  const augment::SpatialSettings settings;
  const auto joints = static_cast<std::size_t>(motion.joint_count());
  std::vector<double> weights(motion.rotations.size());
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = (i % joints) % 2 ? 0.3 : 2.2;
  return augment::blend_positions(dancepro::motion::global_positions(motion),
                                  motion.skeleton.parents, weights,
                                  augment::bone_classes(motion.skeleton, settings),
                                  Eigen::Vector3d(settings.up[0], settings.up[1], settings.up[2]));
}

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// "min a / median b / max c" of `values` × `scale`.
std::string spread(std::vector<double> values, double scale) {
  std::sort(values.begin(), values.end());
  char text[96];
  std::snprintf(text, sizeof text, "min %.3f / median %.3f / max %.3f", scale * values.front(),
                scale * values[values.size() / 2], scale * values.back());
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: bench_kinematics read|fk|directions|ik FILE.bvh [--repeat N] "
                 "[--threads N]\n");
    return 2;
  }
  const std::string job = argv[1];
  int repeat = 1, threads = 1;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    if (flag == "--threads") threads = std::atoi(argv[i + 1]);
  }
  if (job != "read" && job != "fk" && job != "directions" && job != "ik") {
    std::fprintf(stderr, "unknown job '%s'\n", job.c_str());
    return 2;
  }
  namespace motion = dancepro::motion;
  try {
    const Motion dance = motion::motion_from_bvh(motion::read_bvh(argv[2]));
    const auto& canonical = motion::kAistppCanonicalJoints;
    const auto directions = job == "directions" ? motion::bone_directions(dance, canonical)
                                                : std::vector<Eigen::Vector3d>{};
    const auto targets = job == "ik" ? blended_targets(dance) : std::vector<Eigen::Vector3d>{};
    double sink = 0;  // keeps the results alive
    std::vector<double> wall, cpu;
    for (int r = 0; r < repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = process_cpu_seconds();
      if (job == "fk") {
        sink += motion::global_positions(dance).back().x();
      } else if (job == "directions") {
        sink += motion::rotations_from_directions(dance, canonical, directions).rotations[0].w();
      } else if (job == "ik") {
        sink += motion::jacobian_ik(dance, targets, {}, threads).rotations[0].w();
      }
      cpu.push_back(process_cpu_seconds() - cpu_start);
      wall.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("%s: %d frames x %d joints, %d runs, %d thread(s)\n", job.c_str(), dance.frames,
                dance.joint_count(), repeat, threads);
    std::printf("  wall ms: %s\n  cpu ms:  %s\n", spread(wall, 1e3).c_str(),
                spread(cpu, 1e3).c_str());
    if (job == "ik") {
      std::printf("  wall us per frame: %s\n  cpu us per frame:  %s\n",
                  spread(wall, 1e6 / dance.frames).c_str(),
                  spread(cpu, 1e6 / dance.frames).c_str());
    }
    std::printf("  (checksum %g)\n", sink);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
