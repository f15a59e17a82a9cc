// What `enhance` says about a result: the JSON report (`--report`: inputs, model files and their
// provenance, the resolved settings, the skeleton's roles and what was assumed, per-stage
// timings, the song's beats and per beat the dance's timing before and after) and the few lines
// the tool prints.
#pragma once

#include <filesystem>
#include <string>

#include "dancepro/pipeline/enhance.hpp"

namespace dancepro::pipeline {

struct ReportContext {
  std::filesystem::path dance, song, output;
  EnhanceOptions options;
  std::string device = "cpu";
  int threads = 1;
};

// Indented JSON with a final newline; numbers that are not defined are null.
std::string enhance_report_json(const ReportContext& context, const EnhanceResult& result, const Models& models);

// "a.bvh → b.bvh: 2,878 frames at 60 fps, …" and the timing summary, a few lines.
std::string enhance_summary(const ReportContext& context, const EnhanceResult& result);

// Mean and largest |m̂(j) − j| of a result's 60-fps alignment: how much the dance was retimed.
struct RetimingSummary {
  double mean_shift_frames = 0;
  double max_shift_frames = 0;
};
RetimingSummary retiming_summary(const EnhanceResult& result);

}  // namespace dancepro::pipeline
