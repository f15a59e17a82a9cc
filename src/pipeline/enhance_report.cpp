#include "dancepro/pipeline/enhance_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace dancepro::pipeline {
namespace {

using json = nlohmann::ordered_json;  // keys in the order written

json optional_number(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json provenance_json(const ModelProvenance& p) {
  if (p.file.empty()) return nullptr;
  return {{"file", p.file.string()}, {"network", p.network},   {"version", p.version},
          {"bytes", p.bytes},        {"hash", p.content_hash}, {"training_run", p.training_run}};
}

json summary_json(const TimingSummary& s) {
  return {{"beats", s.beats}, {"mean_abs_ms", s.mean_abs_ms}, {"within_50ms", s.within_50ms}};
}

std::string format(const char* pattern, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

}  // namespace

RetimingSummary retiming_summary(const EnhanceResult& result) {
  RetimingSummary s;
  for (std::size_t j = 0; j < result.matched.size(); ++j) {
    const double shift = std::abs(result.matched[j] - static_cast<double>(j));
    s.mean_shift_frames += shift;
    s.max_shift_frames = std::max(s.max_shift_frames, shift);
  }
  if (!result.matched.empty()) s.mean_shift_frames /= static_cast<double>(result.matched.size());
  return s;
}

std::string enhance_report_json(const ReportContext& context, const EnhanceResult& result, const Models& models) {
  const motion::CanonicalRig& rig = result.rig;
  json roles = json::array();
  for (int c = 0; c < motion::kCanonicalJointCount; ++c)
    roles.push_back({{"role", std::string(motion::kCanonicalRoles[c])},
                     {"joint", rig.skeleton.names[rig.canonical[c]]},
                     {"source", motion::role_source_name(rig.sources[c])}});
  json stages = json::array();
  double total = 0;
  for (const StageTime& s : result.stages) {
    stages.push_back({{"stage", s.stage}, {"seconds", s.seconds}});
    total += s.seconds;
  }
  json beats = json::array();
  for (const BeatTiming& b : result.beats)
    beats.push_back({{"time_s", b.time_s}, {"path_ms", b.path_ms}, {"before_ms", optional_number(b.before_ms)},
                     {"after_ms", optional_number(b.after_ms)}});
  const RetimingSummary retiming = retiming_summary(result);
  const json report = {
      {"dancepro", DANCEPRO_VERSION},
      {"inputs",
       {{"dance", {{"file", context.dance.string()},
                   {"frames", result.bvh.frame_count},
                   {"fps", result.bvh.fps()},
                   {"duration_s", result.dance_seconds},
                   {"joints", rig.file_joint_count}}},
        {"song", {{"file", context.song.string()}, {"duration_s", result.song_seconds},
                  {"offset_s", context.options.music_offset_s}}}}},
      {"output", {{"file", context.output.string()}, {"frames", result.bvh.frame_count}, {"fps", result.bvh.fps()}}},
      {"models", {{"align", provenance_json(models.align_file)},
                  {"enhance", provenance_json(models.enhance_file)},
                  {"music_preset", models.music_preset}}},
      {"config", {{"mode", mode_name(context.options.mode)},
                  {"music_offset_s", context.options.music_offset_s},
                  {"band_s", context.options.band_s},
                  {"skeleton", context.options.rig.skeleton},
                  {"up", context.options.rig.up},
                  {"units", context.options.rig.units},
                  {"facing", context.options.rig.facing},
                  {"foot_lock", context.options.foot_lock},
                  {"device", context.device},
                  {"threads", context.threads},
                  {"network_fps", kNetworkFps}}},
      {"skeleton", {{"map", rig.map_name},
                    {"map_file", rig.map_source},
                    {"up_axis", rig.up_axis},
                    {"up_detected", rig.up_detected},
                    {"facing_axis", rig.facing_axis},
                    {"facing_detected", rig.facing_detected},
                    {"units", rig.units.empty() ? json(nullptr) : json(rig.units)},
                    {"metres_per_unit", rig.metres_per_unit},
                    {"scale_vs_aistpp", rig.scale},
                    {"roles", roles},
                    {"assumed", rig.assumptions()}}},
      {"timings_s", {{"stages", stages}, {"total", total}}},
      {"alignment", {{"network_frames", result.network_frames},
                     {"mean_shift_frames", retiming.mean_shift_frames},
                     {"max_shift_frames", retiming.max_shift_frames}}},
      {"music", {{"tempo_bpm", result.tempo_bpm}, {"beat_frames", result.music_beats}}},
      {"timing", {{"from_path", summary_json(summarize_timing(result.beats, TimingColumn::Path))},
                  {"before", summary_json(summarize_timing(result.beats, TimingColumn::Before))},
                  {"after", summary_json(summarize_timing(result.beats, TimingColumn::After))},
                  {"beats", beats}}}};
  return report.dump(1) + "\n";
}

std::string enhance_summary(const ReportContext& context, const EnhanceResult& result) {
  double total = 0;
  for (const StageTime& s : result.stages) total += s.seconds;
  const RetimingSummary retiming = retiming_summary(result);
  const TimingSummary before = summarize_timing(result.beats, TimingColumn::Before);
  const TimingSummary after = summarize_timing(result.beats, TimingColumn::After);
  std::string out = format("%s -> %s: %lld frames at %.4g fps (%.2f s), mode %s, skeleton %s, %.2f s\n",
                           context.dance.string().c_str(), context.output.string().c_str(),
                           static_cast<long long>(result.bvh.frame_count), result.bvh.fps(), result.dance_seconds,
                           mode_name(context.options.mode), result.rig.map_name.c_str(), total);
  for (const std::string& note : result.rig.assumptions())
    if (note.rfind("up axis", 0) != 0 && note.rfind("units", 0) != 0) out += "  assumed " + note + "\n";
  out += format("  retimed by %.1f frames on average (at most %.1f); %zu music beats at %.1f bpm\n",
                retiming.mean_shift_frames, retiming.max_shift_frames, result.music_beats.size(), result.tempo_bpm);
  if (before.beats > 0 || after.beats > 0)
    out += format("  on the beats: %.0f ms off on average before (%.0f%% within 50 ms), %.0f ms after (%.0f%%)\n",
                  before.mean_abs_ms, 100 * before.within_50ms, after.mean_abs_ms, 100 * after.within_50ms);
  return out;
}

}  // namespace dancepro::pipeline
