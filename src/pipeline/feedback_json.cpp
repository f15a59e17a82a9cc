#include "dancepro/pipeline/feedback_json.hpp"

#include "dancepro/io/atomic_file.hpp"
#include "feedback_json_parts.hpp"

namespace dancepro::pipeline {

using namespace feedback_parts;

std::string feedback_json(const DanceFeedback& feedback) {
  json beats = json::array();
  for (const FeedbackBeat& b : feedback.beats)
    beats.push_back({{"time_s", rounded(b.time_s, kSeconds)},
                     {"offset_ms_before", number_or_null(b.before_ms, kMilliseconds)},
                     {"offset_ms_after", number_or_null(b.after_ms, kMilliseconds)},
                     {"offset_ms_before_kinematic", number_or_null(b.before_kinematic_ms, kMilliseconds)}});
  json passages = json::array();
  for (const Passage& p : feedback.worst_passages)
    passages.push_back({{"start_s", rounded(p.start_s, kSeconds)},
                        {"end_s", rounded(p.end_s, kSeconds)},
                        {"mean_abs_offset_ms", rounded(p.mean_abs_ms, kMilliseconds)}});
  json limbs = json::array();
  for (const LimbAmplitude& limb : feedback.limbs) {
    json intervals = json::array();
    for (const AmplitudeInterval& i : limb.intervals)
      intervals.push_back({{"start_s", rounded(i.first / feedback.fps, kSeconds)},
                           {"end_s", rounded(i.end / feedback.fps, kSeconds)},
                           {"ratio", number_or_null(i.ratio, kShare)}});
    const FeedbackLimb& about = kFeedbackLimbs[static_cast<std::size_t>(limb.limb)];
    limbs.push_back({{"limb", std::string(about.key)},
                     {"label", std::string(about.label)},
                     {"ratio", number_or_null(limb.ratio, kShare)},
                     {"intervals", intervals}});
  }
  const json root = {{"schema", kFeedbackSchema},
                     {"version", kFeedbackVersion},
                     {"fps", feedback.fps},
                     {"duration_s", rounded(feedback.duration_s, kSeconds)},
                     {"beats", beats},
                     {"summary", {{"before", summary_json(feedback.before)},
                                  {"after", summary_json(feedback.after)},
                                  {"before_kinematic", summary_json(feedback.before_kinematic)}}},
                     {"worst_passages", passages},
                     {"limbs", limbs}};
  return root.dump(1) + "\n";
}

void write_feedback(const std::filesystem::path& file, const DanceFeedback& feedback) {
  io::write_file_atomically(file, feedback_json(feedback));
}

}  // namespace dancepro::pipeline
