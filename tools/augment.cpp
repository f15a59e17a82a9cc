// augment: paired amateur dances from professional ones (key-pose augmentation, DESIGN §5.3).
//   augment --split LIST.txt --bvh-dir DIR --music-dir DIR --out DIR [--copies 4] [--seed S]
//           [--config FILE] [--threads N] [key=value ...]
//   augment --input DIR [--music-dir DIR | --song-map FILE] --out DIR ...
// Writes <name>_<k>.bvh, <name>_<k>.gt_index.npy and manifest.json into --out; inputs that cannot
// be used are skipped with their reason (stderr and the manifest). Exit status (also in --help):
// 0 every listed dance gave all its copies; 3 some were skipped, the rest written; 2 bad
// arguments or input, or nothing could be made (then no manifest.json is written).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "dancepro/augment/augment_job.hpp"
#include "dancepro/augment/config.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/io/config.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/io/utf8.hpp"

namespace {

// Exit status when some listed dances (or copies) were skipped and the others written: a script
// that runs `augment && train` must not take a partial set for the whole one.
constexpr int kExitSomeSkipped = 3;
// Bounds for the count options: enough for any real run, and printed as plain numbers in the
// range message (CLI::PositiveNumber printed DBL_MAX, 309 digits).
constexpr int kMaxCopies = 10'000;
constexpr int kMaxThreads = 4'096;

}  // namespace

int main(int argc, char** argv) {
  namespace augment = dancepro::augment;
  CLI::App app{"Make paired amateur dances from professional ones: motion beats, key points, "
               "spatial disturbance (bones blended toward standing, then IK) and temporal "
               "disturbance (shifted key points, a monotone warp), with the ground-truth "
               "alignment of each copy (DESIGN 5.3)."};
  augment::InputSources sources;
  augment::AugmentJob job;
  std::string config_file;
  std::vector<std::string> overrides;
  bool dump = false;
  auto* split = app.add_option("--split", sources.split, "list of dance names, one per line");
  auto* input = app.add_option("--input", sources.input_dir, "or: a folder of BVH files (all *.bvh)")
                    ->excludes(split);
  app.add_option("--bvh-dir", sources.bvh_dir, "where the split's <name>.bvh files are")->needs(split);
  app.add_option("--music-dir", sources.music_dir,
                 "songs: <id>.mp3|wav|flac|ogg, the id from the AIST++ name (e.g. mBR0)");
  app.add_option("--song-map", sources.song_map,
                 "lines '<dance name> <song file>' (relative to --music-dir if given), for "
                 "names that are not AIST++'s");
  app.add_option("--out", job.out_dir, "output folder (created if missing)");
  app.add_option("--copies", job.copies, "amateur copies per dance")->check(CLI::Range(1, kMaxCopies));
  app.add_option("--seed", job.seed, "seed: the same seed gives byte-identical output");
  app.add_option("--threads", job.threads, "worker threads (0: all cores)")->check(CLI::Range(0, kMaxThreads));
  app.add_option("--config", config_file, "YAML config (configs/augment.yaml holds the defaults)")
      ->check(CLI::ExistingFile);
  app.add_flag("--dump-config", dump, "print the resolved config (with comments) and exit");
  app.add_flag("--no-progress", [&](std::int64_t) { job.show_progress = false; }, "no progress bar");
  app.add_option("overrides", overrides, "config overrides key=value, e.g. temporal.alpha=0");
  app.set_version_flag("--version", DANCEPRO_VERSION);
  app.footer("Exit status: 0 every listed dance gave all its copies; " + std::to_string(kExitSomeSkipped) +
             " some dances or copies were skipped (each named on stderr and in manifest.json), the others "
             "written; 2 bad arguments or input, or nothing could be made (then no manifest.json is "
             "written); 1 an internal error.");

  return dancepro::io::run_tool(app, argc, argv, [&] {
    dancepro::io::load_config(augment::augment_config_schema(job.config), config_file, overrides);
    augment::validate(job.config);
    if (dump) {
      std::fputs(dancepro::io::dump_config(augment::augment_config_schema(job.config)).c_str(), stdout);
      return 0;
    }
    if (job.out_dir.empty()) throw dancepro::Error("--out is required");
    if (split->count() == 0 && input->count() == 0)
      throw dancepro::Error("give --split LIST --bvh-dir DIR, or --input DIR");

    job.inputs = augment::list_dances(sources);
    const std::size_t listed = job.inputs.dances.size() + job.inputs.skipped.size();
    const augment::AugmentReport report = augment::run_augment_job(job);
    for (const auto& s : report.skipped)
      std::fprintf(stderr, "skipped %s: %s\n", dancepro::io::printable(s.name).c_str(),
                   dancepro::io::printable(s.reason).c_str());
    std::fprintf(stderr, "augment: %zu amateur dances from %zu listed dances into %s (%zu skipped)\n",
                 report.items.size(), listed, job.out_dir.c_str(), report.skipped.size());
    if (report.items.empty())
      throw dancepro::Error(job.out_dir.string(), "nothing could be made: every input was skipped (no manifest written)");
    return report.skipped.empty() ? 0 : kExitSomeSkipped;
  });
}
