// The files `enhance` writes for one dance, each atomically (complete or absent): the BVH, and on
// request the alignment (`--alignment-out`: float64 [frames], per output frame the fractional
// input frame it shows — the form eval's TimeError compares with gt_index), the report, the
// affinity plot, and the dancer's feedback and its picture (feedback.hpp).
#pragma once

#include <filesystem>

#include "dancepro/pipeline/enhance.hpp"
#include "dancepro/pipeline/enhance_report.hpp"

namespace dancepro::pipeline {

struct OutputPaths {
  std::filesystem::path bvh;
  std::filesystem::path alignment;  // empty: none
  std::filesystem::path report;     // empty: none
  std::filesystem::path plot;       // empty: none; .svg or .png
  std::filesystem::path feedback;       // empty: none; JSON (feedback_json.hpp)
  std::filesystem::path feedback_plot;  // empty: none; .svg (feedback_plot.hpp)
  int decimals = 6;                 // of the BVH's MOTION values
};

// Throws dancepro::Error for an output that is one of the inputs (never overwritten), a plot
// that is neither .svg nor .png or a feedback plot that is not .svg, before anything is written.
void check_outputs(const OutputPaths& paths, const std::filesystem::path& dance, const std::filesystem::path& song);

// The feedback reads the dance (context.dance) again and is computed before anything is written.
void write_outputs(const OutputPaths& paths, const ReportContext& context, const EnhanceResult& result,
                   const Models& models);

// One dance from its files to its outputs: the outputs checked (check_outputs; and a plot needs an
// alignment, which --mode spatial does not compute), the dance enhanced (the affinity kept when
// a plot is asked for), everything written. `context` gives the device and threads; its files and
// options are filled in. Returns the result and the context the report was written with.
struct WrittenResult {
  EnhanceResult result;
  ReportContext context;
};
WrittenResult enhance_to_files(const Enhancer& enhancer, const std::filesystem::path& dance,
                               const std::filesystem::path& song, const EnhanceOptions& options,
                               const OutputPaths& paths, ReportContext context,
                               const audio::DecodeOptions& decoding = {});

}  // namespace dancepro::pipeline
