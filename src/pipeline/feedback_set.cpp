#include "dancepro/pipeline/feedback_set.hpp"

#include <cmath>
#include <numeric>
#include <system_error>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/pipeline/feedback_json.hpp"
#include "feedback_json_parts.hpp"

namespace dancepro::pipeline {
namespace {

using namespace feedback_parts;

CanonicalTrack track_of(const eval::DancePositions& dance) {
  return canonical_track(dance.global, dance.skeleton.joint_count(), dance.canonical, dance.fps);
}

DanceFeedback feedback_of(const eval::AmateurDanceData& input, const eval::AmateurDanceData& enhanced, bool path_timing) {
  const CanonicalTrack in = track_of(input.positions);
  const CanonicalTrack out = track_of(enhanced.positions);
  const double fps = input.positions.fps;
  const int frames = track_at_rate(in, kNetworkFps).frames;
  std::vector<double> alignment = enhanced.alignment;
  if (alignment.empty()) {  // the untouched timing
    alignment.resize(static_cast<std::size_t>(input.positions.frames));
    std::iota(alignment.begin(), alignment.end(), 0.0);
  }
  const std::vector<double> matched = matched_from_alignment(alignment, fps, frames);
  // The set's beats are frames at the dance's rate (eval::song_beat_frames); the feedback's at 60.
  std::vector<int> beats;
  for (const int b : input.music_beats) beats.push_back(static_cast<int>(std::lround(b * kNetworkFps / fps)));
  const std::vector<BeatTiming> timing = track_beat_timing(beats, matched, in, out);
  return dance_feedback(FeedbackInputs{.music_beats = beats,
                                       .matched = matched,
                                       .beats = timing,
                                       .input = in,
                                       .output = out,
                                       .duration_s = static_cast<double>(input.positions.frames) / fps,
                                       .path_timing = path_timing});
}

std::string feedback_file_name(const std::string& dance) { return dance + ".feedback.json"; }

}  // namespace

std::vector<DanceFeedback> set_feedback(const eval::PositionSet& input, const eval::PositionSet& enhanced, bool path_timing) {
  if (!input.has_music_beats) throw Error("feedback needs the songs' beats: load the set with its music beats");
  if (input.amateurs.size() != enhanced.amateurs.size())
    throw Error("feedback: the enhanced set has " + std::to_string(enhanced.amateurs.size()) + " dances, the input " +
                std::to_string(input.amateurs.size()));
  std::vector<DanceFeedback> out;
  for (std::size_t i = 0; i < input.amateurs.size(); ++i) {
    const eval::AmateurDanceData& dance = input.amateurs[i];
    try {
      out.push_back(feedback_of(dance, enhanced.amateurs[i], path_timing));
    } catch (const Error& e) {
      if (!e.file().empty()) throw;
      throw Error(enhanced.amateurs[i].positions.bvh.string(), e.message());
    }
  }
  return out;
}

std::string feedback_set_json(const eval::AmateurManifest& manifest, std::span<const DanceFeedback> feedback) {
  if (feedback.size() != manifest.dances.size())
    throw Error(manifest.file.string(), "feedback for " + std::to_string(feedback.size()) + " of " +
                                            std::to_string(manifest.dances.size()) + " dances");
  std::vector<FeedbackBeat> pooled;
  std::vector<double> input_sum(kFeedbackLimbs.size(), 0), output_sum(kFeedbackLimbs.size(), 0);
  json items = json::array();
  for (std::size_t i = 0; i < feedback.size(); ++i) {
    const DanceFeedback& f = feedback[i];
    pooled.insert(pooled.end(), f.beats.begin(), f.beats.end());
    json limbs = json::object();
    for (const LimbAmplitude& limb : f.limbs) {
      for (const AmplitudeInterval& interval : limb.intervals) {
        input_sum[static_cast<std::size_t>(limb.limb)] += interval.input_extent;
        output_sum[static_cast<std::size_t>(limb.limb)] += interval.output_extent;
      }
      limbs[std::string(kFeedbackLimbs[static_cast<std::size_t>(limb.limb)].key)] = number_or_null(limb.ratio, kShare);
    }
    json worst = nullptr;
    if (!f.worst_passages.empty()) {
      const Passage& p = f.worst_passages.front();
      worst = {{"start_s", rounded(p.start_s, kSeconds)},
               {"end_s", rounded(p.end_s, kSeconds)},
               {"mean_abs_offset_ms", rounded(p.mean_abs_ms, kMilliseconds)}};
    }
    items.push_back({{"name", manifest.dances[i].name},
                     {"feedback", feedback_file_name(manifest.dances[i].name)},
                     {"before", summary_json(f.before)},
                     {"after", summary_json(f.after)},
                     {"before_kinematic", summary_json(f.before_kinematic)},
                     {"worst_passage", worst},
                     {"limbs", limbs}});
  }
  json limbs = json::array();
  for (std::size_t l = 0; l < kFeedbackLimbs.size(); ++l)
    limbs.push_back({{"limb", std::string(kFeedbackLimbs[l].key)},
                     {"label", std::string(kFeedbackLimbs[l].label)},
                     {"ratio", input_sum[l] > 0 ? json(rounded(output_sum[l] / input_sum[l], kShare)) : json(nullptr)}});
  const json root = {{"schema", "dancepro.feedback_set"},
                     {"version", 1},
                     {"manifest", manifest.file.string()},
                     {"dances", feedback.size()},
                     {"summary", {{"before", summary_json(summarize_feedback(pooled, FeedbackColumn::Before))},
                                  {"after", summary_json(summarize_feedback(pooled, FeedbackColumn::After))},
                                  {"before_kinematic",
                                   summary_json(summarize_feedback(pooled, FeedbackColumn::BeforeKinematic))},
                                  {"beats", pooled.size()}}},
                     {"limbs", limbs},
                     {"items", items}};
  return root.dump(1) + "\n";
}

void write_set_feedback(const std::filesystem::path& folder, const eval::AmateurManifest& manifest,
                        std::span<const DanceFeedback> feedback) {
  // The summary first, in memory: a mismatch is found before any file is written.
  const std::string summary = feedback_set_json(manifest, feedback);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw Error(folder.string(), "cannot make the feedback folder" + (ec ? ": " + ec.message() : std::string()));
  for (std::size_t i = 0; i < feedback.size(); ++i)
    write_feedback(folder / feedback_file_name(manifest.dances[i].name), feedback[i]);
  io::write_file_atomically(folder / "feedback_set.json", summary);
}

}  // namespace dancepro::pipeline
