#include "dancepro/pipeline/enhance_outputs.hpp"

#include <optional>
#include <system_error>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/pipeline/affinity_plot.hpp"
#include "dancepro/pipeline/feedback.hpp"
#include "dancepro/pipeline/feedback_json.hpp"
#include "dancepro/pipeline/feedback_plot.hpp"

namespace dancepro::pipeline {
namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

void check_outputs(const OutputPaths& paths, const std::filesystem::path& dance, const std::filesystem::path& song) {
  for (const auto* out : {&paths.bvh, &paths.alignment, &paths.report, &paths.plot, &paths.feedback, &paths.feedback_plot}) {
    if (out->empty()) continue;
    for (const auto* in : {&dance, &song})
      if (same_file(*out, *in)) throw Error(out->string(), "is an input of this run; an output never overwrites an input");
  }
  if (!paths.plot.empty() && plot_format_of(paths.plot).empty())
    throw Error(paths.plot.string(), "a plot is .svg or .png");
  if (!paths.feedback_plot.empty() && plot_format_of(paths.feedback_plot) != "svg")
    throw Error(paths.feedback_plot.string(), "a feedback plot is .svg");
}

void write_outputs(const OutputPaths& paths, const ReportContext& context, const EnhanceResult& result,
                   const Models& models) {
  std::optional<DanceFeedback> feedback;
  if (!paths.feedback.empty() || !paths.feedback_plot.empty())
    feedback = dance_feedback(result, motion::read_bvh(context.dance), needs_alignment(context.options.mode));
  motion::write_bvh(paths.bvh, result.bvh, {.decimals = paths.decimals});
  if (!paths.alignment.empty()) {
    const std::int64_t shape[] = {static_cast<std::int64_t>(result.alignment.size())};
    io::write_npy<double>(paths.alignment, result.alignment, shape);
  }
  if (!paths.report.empty()) io::write_file_atomically(paths.report, enhance_report_json(context, result, models));
  if (!paths.plot.empty()) write_affinity_plot(paths.plot, result);
  if (!paths.feedback.empty()) write_feedback(paths.feedback, *feedback);
  if (!paths.feedback_plot.empty()) write_feedback_plot(paths.feedback_plot, *feedback);
}

WrittenResult enhance_to_files(const Enhancer& enhancer, const std::filesystem::path& dance,
                               const std::filesystem::path& song, const EnhanceOptions& options,
                               const OutputPaths& paths, ReportContext context, const audio::DecodeOptions& decoding) {
  check_outputs(paths, dance, song);
  if (!paths.plot.empty() && !computes_alignment(enhancer.models(), options.mode))
    throw Error(paths.plot.string(), options.mode == EnhanceMode::Spatial
                                         ? "a plot shows the alignment, which --mode spatial does not compute"
                                         : "a plot shows the alignment, and this enhancement model was trained without one");
  context.dance = dance;
  context.song = song;
  context.output = paths.bvh;
  context.options = options;
  context.options.keep_affinity = !paths.plot.empty();
  WrittenResult written{enhancer.enhance_files(dance, song, context.options, decoding), context};
  write_outputs(paths, written.context, written.result, enhancer.models());
  return written;
}

}  // namespace dancepro::pipeline
