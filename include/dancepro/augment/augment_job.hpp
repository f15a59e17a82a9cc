// A whole `augment` run: every dance × copies, in parallel, into an output folder.
//
// Per copy it writes <name>_<k>.gt_index.npy (float64 [frames]) and <name>_<k>.bvh (the
// professional's hierarchy), each atomically, and at the end manifest.json (manifest.hpp). The
// files depend only on the inputs, the config and the seed — not on the thread count or on which
// other dances are in the list (RngStream::Dancepro).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/dance_inputs.hpp"
#include "dancepro/augment/manifest.hpp"

namespace dancepro::augment {

struct AugmentJob {
  DanceList inputs;               // list_dances; its skipped inputs are carried into the report
  std::filesystem::path out_dir;  // created if missing
  int copies = 4;                 // k = 1…copies
  std::uint64_t seed = 0;
  int threads = 0;                // worker threads over dances; 0: all cores
  AugmentConfig config;
  bool show_progress = true;      // io::Progress on stderr
};

struct AugmentReport {
  std::vector<ManifestItem> items;     // what was written, in input order
  std::vector<SkippedInput> skipped;   // listed inputs first, then those that failed, in order
};

// Runs the job. An input that cannot be augmented (unreadable BVH, too short, missing joints, no
// acceptable shifts) is skipped with its reason; the others go on. Throws dancepro::Error for a
// bad config or when an output cannot be written (then no partial file is left behind).
AugmentReport run_augment_job(const AugmentJob& job);

}  // namespace dancepro::augment
