// How `eval` shows the metrics of a set: a readable table, and JSON that records every option used
// (DESIGN §6.7: "every report states which were used"); and several sets side by side — the
// untouched input and what a model made of it — in the layout of the paper's Table 2.
#pragma once

#include <span>
#include <string>

#include "dancepro/eval/set_metrics.hpp"

namespace dancepro::eval {

// Option values as the tool's flags spell them ("root-centred", "frames", "union", …).
std::string option_name(PoseSpace space);
std::string option_name(Pooling pooling);
std::string option_name(FeatureNormalisation normalisation);
std::string option_name(BeatAlignVariant variant);

// What a set of dances is, for the reports.
struct SetLabel {
  std::string name = "untouched input";  // "untouched input", "enhanced (data/models)", …
  std::string alignment = "identity (amateur frame j at music frame j); poses at the same frame index";
  std::string alignment_key = "identity";  // the JSON's "alignment"
};

// The summary table; with `per_dance`, one line per dance first.
std::string format_set_table(const AmateurManifest& manifest, const SetMetrics& metrics, const EvalOptions& options,
                             bool per_dance, const SetLabel& label = {});

// {"manifest", "schema", "alignment", "options": {...}, "metrics": {...}, "dances": [...]},
// indented, with a final newline.
std::string format_set_json(const AmateurManifest& manifest, const SetMetrics& metrics, const EvalOptions& options,
                            const SetLabel& label = {});

// One row of a comparison: a set's label (the table's first column) and its metrics.
struct ComparisonRow {
  std::string label;  // "Input", "Ours (data/models)", …
  SetMetrics metrics;
};

// The rows side by side (TimeError, PoseError, FID_k, FID_g, Beat Align Score): as text, and as a
// Markdown table for docs/ (the paper's Table 2 layout).
std::string format_comparison_table(std::span<const ComparisonRow> rows, const EvalOptions& options);
std::string format_comparison_markdown(std::span<const ComparisonRow> rows, const EvalOptions& options);

// {"manifest", "options", "rows": [{"label", "metrics", "dances"}, …]}: every row of a comparison.
std::string format_comparison_json(const AmateurManifest& manifest, std::span<const ComparisonRow> rows,
                                   const EvalOptions& options);

}  // namespace dancepro::eval
