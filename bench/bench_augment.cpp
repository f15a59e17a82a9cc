// Where the time of key-pose augmentation goes, one thread, stage by stage, over the first
// --limit dances of a split list (default all): reading and parsing the BVH, the analysis (FK,
// motion beats, key points), the spatial part (draws, blend, Jacobian IK), the temporal part
// (shifts, warp, ground truth) and formatting the amateur BVH (not written). Stages are timed in
// CPU time of the thread, so that a busy machine does not inflate them.
//
//   bench_augment --split LIST.txt --bvh-dir DIR [--copies 4] [--limit N] [key=value ...]
//
// The whole job (all cores, files written) is what `augment` does; bench/RESULTS.md times that.
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dancepro/augment/augment_dance.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/augment/ground_truth.hpp"
#include "dancepro/augment/spatial_disturbance.hpp"
#include "dancepro/augment/temporal_disturbance.hpp"
#include "dancepro/io/config.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/jacobian_ik.hpp"

namespace {

// CPU seconds of the calling thread.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Clock {
  static double now() { return thread_seconds(); }
};

double seconds_since(double start) { return thread_seconds() - start; }

}  // namespace

int main(int argc, char** argv) {
  namespace augment = dancepro::augment;
  augment::InputSources sources;
  int copies = 4;
  std::size_t limit = 0;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--split" && i + 1 < argc) sources.split = argv[++i];
    else if (arg == "--bvh-dir" && i + 1 < argc) sources.bvh_dir = argv[++i];
    else if (arg == "--copies" && i + 1 < argc) copies = std::atoi(argv[++i]);
    else if (arg == "--limit" && i + 1 < argc) limit = std::strtoul(argv[++i], nullptr, 10);
    else overrides.push_back(arg);
  }
  if (sources.split.empty() || sources.bvh_dir.empty() || copies < 1) {
    std::fprintf(stderr, "usage: bench_augment --split LIST.txt --bvh-dir DIR [--copies 4] [--limit N] [key=value ...]\n");
    return 2;
  }
  augment::AugmentConfig config;
  dancepro::io::load_config(augment::augment_config_schema(config), {}, overrides);
  const augment::Quirks quirks = augment::quirks_of(config);
  auto dances = augment::list_dances(sources).dances;
  if (limit > 0 && dances.size() > limit) dances.resize(limit);

  double read = 0, analyse = 0, spatial = 0, temporal = 0, format = 0;
  long long frames = 0;
  std::size_t bytes = 0;
  for (const auto& dance : dances) {
    auto start = Clock::now();
    const auto layout = dancepro::motion::read_bvh(dance.bvh);
    const auto professional = dancepro::motion::motion_from_bvh(layout);
    read += seconds_since(start);
    start = Clock::now();
    const auto analysis = augment::analyse_dance(professional, config);
    analyse += seconds_since(start);
    const auto& keys = analysis.keys.frames;
    for (int k = 1; k <= copies; ++k) {
      auto stream = augment::make_stream(augment::RngStream::Dancepro,
                                         augment::copy_seed(augment::RngStream::Dancepro, 0, dance.name, 0, k));
      start = Clock::now();
      const int joints = professional.joint_count();
      const auto key_weights = augment::draw_spatial_weights(stream, joints, static_cast<int>(keys.size()),
                                                             config.spatial.alpha, config.spatial.beta);
      const auto weights = augment::frame_weights(keys, key_weights, joints, professional.frames);
      const auto targets = augment::blend_positions(analysis.positions, professional.skeleton.parents,
                                                    weights, analysis.classes, Eigen::Vector3d::UnitY());
      const auto disturbed = dancepro::motion::jacobian_ik(professional, targets, config.ik, 1);
      spatial += seconds_since(start);
      start = Clock::now();
      const auto shifted = augment::draw_shifts(stream, keys, professional.frames, config.temporal, quirks);
      const auto sources_t = augment::warp_sources(keys, shifted.knots, professional.frames, quirks);
      const auto amateur = augment::sample_frames(disturbed, sources_t, augment::RotationBlend::Slerp);
      const auto gt = augment::gt_index(keys, shifted.knots, professional.frames);
      temporal += seconds_since(start);
      start = Clock::now();
      bytes += dancepro::motion::format_bvh(dancepro::motion::bvh_from_motion(amateur, layout),
                                            {.decimals = config.bvh_decimals}).size();
      format += seconds_since(start);
      frames += professional.frames;
    }
  }
  const double total = read + analyse + spatial + temporal + format;
  std::printf("%zu dances x %d copies, %lld amateur frames, %.1f MB of BVH text\n", dances.size(),
              copies, frames, bytes / 1e6);
  std::printf("read+parse %.2f s | analyse %.2f s | spatial (blend + IK) %.2f s | temporal %.2f s | "
              "format BVH %.2f s | total %.2f s = %.0f frames per CPU second\n",
              read, analyse, spatial, temporal, format, total, frames / total);
  return 0;
}
