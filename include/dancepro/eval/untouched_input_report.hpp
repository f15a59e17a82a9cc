// How `eval` shows the untouched-input metrics: a readable table, and JSON that records every
// option used (DESIGN §6.7: "every report states which were used").
#pragma once

#include <string>

#include "dancepro/eval/untouched_input.hpp"

namespace dancepro::eval {

// Option values as the tool's flags spell them ("root-centred", "frames", "union", …).
std::string option_name(PoseSpace space);
std::string option_name(Pooling pooling);
std::string option_name(FeatureNormalisation normalisation);
std::string option_name(BeatAlignVariant variant);

// The summary table; with `per_dance`, one line per dance first.
std::string format_untouched_input_table(const AmateurManifest& manifest, const UntouchedInputMetrics& metrics,
                                         const UntouchedInputOptions& options, bool per_dance);

// {"manifest", "schema", "alignment", "options": {...}, "metrics": {...}, "dances": [...]},
// indented, with a final newline.
std::string format_untouched_input_json(const AmateurManifest& manifest, const UntouchedInputMetrics& metrics,
                                        const UntouchedInputOptions& options);

}  // namespace dancepro::eval
