// The augment job: dances in parallel, atomic outputs per copy, the manifest at the end.
#include "dancepro/augment/augment_job.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dancepro/augment/augment_dance.hpp"
#include "dancepro/augment/random_stream.hpp"
#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/io/parallel_for.hpp"
#include "dancepro/io/progress.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/motion/bvh.hpp"

namespace dancepro::augment {
namespace {

namespace fs = std::filesystem;

// What one dance gave: its copies, or why (some of) it was skipped.
struct DanceOutcome {
  std::vector<ManifestItem> items;
  std::vector<SkippedInput> skipped;
};

ManifestItem describe(const DanceInput& input, int copy, std::uint64_t seed,
                      const motion::Motion& professional, const DanceAnalysis& analysis,
                      AmateurDance&& amateur) {
  ManifestItem item;
  item.input = input;
  item.copy = copy;
  item.seed = seed;
  item.frames = professional.frames;
  item.fps = professional.fps;
  item.joint_names = professional.skeleton.names;
  item.classes = analysis.classes;
  item.beats = std::move(amateur.beats);
  item.keys = std::move(amateur.keys);
  item.key_weights = std::move(amateur.key_weights);
  item.shifts = std::move(amateur.shifts);
  item.shift_draws = amateur.shift_draws;
  item.hemisphere_flips = amateur.hemisphere_flips;
  item.gt_last_floored = amateur.gt_last_floored;
  return item;
}

// Why a copy cannot be written, or an empty string: a NaN or inf in its ground truth or its BVH
// values (IK or the warp overflowed on a dance with absurd values) would be written as "nan".
std::string non_finite_reason(std::span<const double> gt_index, std::span<const double> values) {
  for (std::size_t j = 0; j < gt_index.size(); ++j)
    if (!std::isfinite(gt_index[j]))
      return "its ground truth is not finite at music frame " + std::to_string(j);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return "its BVH value " + std::to_string(i) + " is not finite (the dance's values are too large)";
  return {};
}

// A copy's two files, both written to temporaries and only then moved into place, the ground
// truth first: a <stem>.bvh is never visible without the <stem>.gt_index.npy it goes with. (A
// kill between the two renames leaves a .gt_index.npy alone, which no reader looks for without
// its .bvh; and manifest.json, written last, lists only complete copies.)
void write_copy(const fs::path& stem, std::span<const double> gt_index, const motion::BvhFile& bvh,
                const motion::BvhWriteOptions& options, const std::function<void()>& before_commit) {
  const std::int64_t shape[] = {static_cast<std::int64_t>(gt_index.size())};
  const std::vector<std::byte> npy = io::serialize_npy(io::DType::Float64, shape, gt_index.data());
  const std::string text = motion::format_bvh(bvh, options);
  io::AtomicFile truth(fs::path(stem.string() + ".gt_index.npy"));
  truth.stream().write(reinterpret_cast<const char*>(npy.data()), static_cast<std::streamsize>(npy.size()));
  io::AtomicFile dance(fs::path(stem.string() + ".bvh"));
  dance.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  truth.finish();
  dance.finish();
  before_commit();
  truth.commit();
  dance.commit();
}

// Reads, analyses and augments one dance; writes its copies. Errors about the input become
// skipped entries; errors about the output propagate.
DanceOutcome augment_one(const DanceInput& input, const AugmentJob& job, int ik_threads,
                         const std::function<void()>& before_commit) {
  DanceOutcome outcome;
  motion::BvhFile layout;
  motion::Motion professional;
  DanceAnalysis analysis;
  try {
    layout = motion::read_bvh(input.bvh);
    professional = motion::motion_from_bvh(layout);
    // The authors' augmentation (IK included) models a rigid skeleton with the OFFSETs as bones.
    if (!professional.translations.empty())
      throw Error(input.bvh.string(), "position channels on joints other than the root: the augmentation takes "
                                      "a skeleton whose only translated joint is its root (AIST++'s layout)");
    analysis = analyse_dance(professional, job.config);
  } catch (const Error& e) {
    outcome.skipped.push_back({input.name, e.what()});
    return outcome;
  }
  const RngStream rng = rng_stream_of(job.config);
  const motion::BvhWriteOptions bvh_options{.decimals = job.config.bvh_decimals};
  for (int k = 1; k <= job.copies; ++k) {
    const std::uint64_t seed = copy_seed(rng, job.seed, input.name, input.split_index, k);
    auto stream = make_stream(rng, seed);
    std::optional<AmateurDance> amateur;
    try {
      amateur = augment_dance(professional, analysis, job.config, stream, ik_threads);
    } catch (const Error& e) {
      outcome.skipped.push_back({amateur_stem(input.name, k), e.what()});
      continue;
    }
    const motion::BvhFile copy = motion::bvh_from_motion(amateur->motion, layout);
    if (const std::string why = non_finite_reason(amateur->gt_index, copy.values); !why.empty()) {
      outcome.skipped.push_back({amateur_stem(input.name, k), why});
      continue;
    }
    write_copy(job.out_dir / amateur_stem(input.name, k), amateur->gt_index, copy, bvh_options,
               before_commit);
    outcome.items.push_back(
        describe(input, k, seed, professional, analysis, std::move(*amateur)));
  }
  return outcome;
}

}  // namespace

AugmentReport run_augment_job(const AugmentJob& job) {
  validate(job.config);
  if (job.copies < 1) throw Error("copies must be >= 1");
  std::error_code ec;
  fs::create_directories(job.out_dir, ec);
  if (ec) throw Error(job.out_dir.string(), "cannot create the output folder: " + ec.message());

  const auto& dances = job.inputs.dances;
  const int workers =
      std::max(1, std::min<int>(io::resolve_threads(job.threads), static_cast<int>(dances.size())));
  // Dances run in parallel; a dance's IK gets the threads that dances leave idle.
  const int ik_threads = std::max(1, io::resolve_threads(job.threads) / workers);

  std::vector<DanceOutcome> outcomes(dances.size());
  std::mutex progress_lock;
  std::optional<io::Progress> progress;  // finishes its line on the way out, also when a dance fails
  if (job.show_progress) progress.emplace("augment", static_cast<std::int64_t>(dances.size()), "dances");
  // A manifest already in the folder describes copies this run is about to replace: it goes
  // before the first of them does, so that a run that dies (or is killed) midway leaves no
  // manifest at all rather than one that describes other files.
  const fs::path manifest_path = job.out_dir / "manifest.json";
  std::once_flag old_manifest_removed;
  const std::function<void()> before_commit = [&] {
    std::call_once(old_manifest_removed, [&] {
      std::error_code error;
      fs::remove(manifest_path, error);
      if (error) throw Error(manifest_path.string(), "cannot remove the old manifest: " + error.message());
    });
  };

  // The first dance that fails stops the others from starting; its error is the job's.
  io::parallel_for(dances.size(), workers, [&](std::size_t i) {
    outcomes[i] = augment_one(dances[i], job, ik_threads, before_commit);
    const std::lock_guard lock(progress_lock);
    if (progress) progress->advance();
  });
  if (progress) progress->finish();

  AugmentReport report;
  report.skipped = job.inputs.skipped;
  for (auto& outcome : outcomes) {
    std::move(outcome.items.begin(), outcome.items.end(), std::back_inserter(report.items));
    std::move(outcome.skipped.begin(), outcome.skipped.end(), std::back_inserter(report.skipped));
  }
  // With nothing made there is nothing to describe: no manifest (and any old one is untouched,
  // since no file it names was replaced).
  if (report.items.empty()) return report;
  const ManifestContext context{job.out_dir, job.seed, job.copies, job.config};
  io::write_file_atomically(manifest_path, format_manifest(context, report.items, report.skipped));
  return report;
}

}  // namespace dancepro::augment
