// A whole `augment` run: every dance × copies, in parallel, into an output folder.
//
// Per copy it writes <name>_<k>.gt_index.npy (float64 [frames]) and <name>_<k>.bvh (the
// professional's hierarchy): both to temporaries, then both moved into place, the ground truth
// first, so that a .bvh is never there without its .gt_index.npy. At the end it writes
// manifest.json (manifest.hpp), the record of a finished run: an old manifest is removed before
// the first copy replaces a file, so that a run that dies midway leaves none, and a run that made
// nothing writes none. The files depend only on the inputs, the config and the seed — not on the
// thread count or on which other dances are in the list (RngStream::Dancepro).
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
// acceptable shifts, a copy that is not finite) is skipped with its reason; the others go on.
// Throws dancepro::Error for a bad config or when an output cannot be written (then no partial
// file is left behind). With every input skipped, report.items is empty and no manifest is
// written (the caller reports the failure).
AugmentReport run_augment_job(const AugmentJob& job);

}  // namespace dancepro::augment
