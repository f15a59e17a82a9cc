#include "dancepro/eval/set_report.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "dancepro/io/error.hpp"
#include "dancepro/io/utf8.hpp"

namespace dancepro::eval {
namespace {

using json = nlohmann::ordered_json;  // keys in the order written: options before results

std::string pose_label(const EvalOptions& options) {
  return option_name(options.pose_space) + ", " + (options.pose_include_root ? "21" : "20") + " joints";
}

std::string kinetic_label(const EvalOptions& options) {
  return options.kinetic.legacy_energy_expenditure ? "legacy EE" : "fixed EE";
}

std::string line(const char* format, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

std::string spread_row(const std::string& label, double value, const Summary& s) {
  return line("%-46s %9.4f %9.4f %9.4f %9.4f\n", label.c_str(), value, s.min, s.median, s.max);
}

// A FID value, or why it means nothing.
std::string fid_text(double value, const std::vector<int>& unscalable) {
  if (std::isnan(value)) return "n/a: needs at least 2 amateur and 2 professional dances";
  if (unscalable.empty()) return line("%9.4f", value);
  std::string dims;
  for (const int d : unscalable) {
    if (!dims.empty()) dims += ',';
    dims += std::to_string(d);
  }
  return line("ill-defined (%.3g): dimension(s) %s constant in the reference set; try --norm union", value,
              dims.c_str());
}

// JSON has no NaN: a metric that was not computed (NaN) is null. An infinite one is an overflow
// that must not pass as "not computed", nor be written as nlohmann's null.
json number_or_null(double value) {
  if (std::isinf(value)) throw Error("a metric is infinite: refusing to write it as JSON");
  return std::isnan(value) ? json(nullptr) : json(value);
}

json finite_number(double value) {
  if (!std::isfinite(value)) throw Error("a metric is not finite: refusing to write it as JSON");
  return value;
}

// JSON holds only UTF-8; a path is bytes (a folder named in Latin-1): those bytes become \xNN.
std::string json_text(const std::string& text) { return io::escape_invalid_utf8(text); }

json summary_json(double value, const Summary& s) {
  return {{"value", finite_number(value)}, {"mean", finite_number(s.mean)}, {"min", finite_number(s.min)},
          {"median", finite_number(s.median)}, {"max", finite_number(s.max)}};
}

}  // namespace

std::string option_name(PoseSpace space) { return space == PoseSpace::Global ? "global" : "root-centred"; }

std::string option_name(Pooling pooling) { return pooling == Pooling::Frames ? "frames" : "dances"; }

std::string option_name(FeatureNormalisation normalisation) {
  switch (normalisation) {
    case FeatureNormalisation::Reference: return "reference";
    case FeatureNormalisation::Union: return "union";
    case FeatureNormalisation::None: return "none";
  }
  return "reference";
}

std::string option_name(BeatAlignVariant variant) { return variant == BeatAlignVariant::Aist ? "aist" : "bailando"; }

std::string format_set_table(const AmateurManifest& manifest, const SetMetrics& metrics, const EvalOptions& options,
                             bool per_dance, const SetLabel& label) {
  std::string out;
  out += line("%s: %zu amateur dances of %s (schema %s) vs %zu professional dances\n", label.name.c_str(),
              metrics.dances.size(), manifest.file.string().c_str(), manifest.schema.c_str(),
              metrics.reference_count);
  out += "alignment: " + label.alignment + "\n\n";
  if (per_dance) {
    out += line("%-46s %9s %9s %9s %9s %9s\n", "dance", "frames", "TE", "PE", "BAS", "BAS pro");
    for (const DanceMetrics& d : metrics.dances)
      out += line("%-46s %9lld %9.4f %9.4f %9.4f %9.4f\n", d.name.c_str(), static_cast<long long>(d.frames),
                  d.time_error, d.pose_error, d.beat_align, d.professional_beat_align);
    out += "\n";
  }
  out += line("%-46s %9s %9s %9s %9s\n", "metric", "value", "min", "median", "max");
  const std::string pooled = options.pooling == Pooling::Frames ? ", frame-pooled" : "";
  out += spread_row("TimeError (frames" + pooled + ")", metrics.time_error, metrics.time_error_spread);
  out += spread_row("PoseError (" + pose_label(options) + pooled + ")", metrics.pose_error,
                    metrics.pose_error_spread);
  const std::string norm = option_name(options.fid_normalisation) + " norm";
  out += line("%-46s %s\n", ("FID_k (63-dim, " + kinetic_label(options) + ", " + norm + ")").c_str(),
              fid_text(metrics.fid_k, metrics.fid_k_unscalable).c_str());
  if (options.geometric)
    out += line("%-46s %s\n",
                ("FID_g (32-dim, " + line("%.4f", metrics.smpl_metres_per_unit) + " m/unit, " + norm + ")").c_str(),
                fid_text(metrics.fid_g, metrics.fid_g_unscalable).c_str());
  const std::string beat_align = "BeatAlign (" + option_name(options.beat_align) + ", sigma 3 frames)";
  if (std::isfinite(metrics.beat_align))
    out += line("%-46s %9.4f  (professional %.4f)\n", beat_align.c_str(), metrics.beat_align,
                metrics.professional_beat_align);
  else
    out += line("%-46s %9s  (no music beats: --no-beat-align, or a build without an audio decoder)\n",
                beat_align.c_str(), "-");
  out += "(TE/PE value: mean over " + std::string(options.pooling == Pooling::Frames ? "frames" : "dances") +
         "; min/median/max over dances; PE in skeleton units)\n";
  return out;
}

namespace {

json options_json(const SetMetrics& metrics, const EvalOptions& options) {
  json smpl = json::object();
  for (std::size_t i = 0; i < kSmplJointNames.size(); ++i)
    smpl[std::string(kSmplJointNames[i])] = options.smpl_roles.role[i];
  return {{"joint_map", json_text(metrics.joint_map)},
          {"pose_space", option_name(options.pose_space)},
          {"pose_joints", options.pose_include_root ? 21 : 20},
          {"pool", option_name(options.pooling)},
          {"kinetic",
           {{"joints", 21}, {"positions", "global"}, {"window", options.kinetic.window},
            {"up_axis", options.kinetic.up_axis}, {"legacy_ee", options.kinetic.legacy_energy_expenditure}}},
          {"fid_norm", option_name(options.fid_normalisation)},
          {"fid_reference", "the distinct professional dances of the manifest"},
          {"fid_g", options.geometric},
          {"fid_g_joints", smpl},
          {"beat_align", option_name(options.beat_align)},
          {"music_beats", "exact preset"}};
}

json metrics_json(const SetMetrics& metrics) {
  return {{"time_error", summary_json(metrics.time_error, metrics.time_error_spread)},
          {"pose_error", summary_json(metrics.pose_error, metrics.pose_error_spread)},
          {"fid_k", number_or_null(metrics.fid_k)},
          {"fid_k_unscalable_dimensions", metrics.fid_k_unscalable},
          {"fid_g", number_or_null(metrics.fid_g)},
          {"fid_g_unscalable_dimensions", metrics.fid_g_unscalable},
          {"fid_g_metres_per_unit", number_or_null(metrics.smpl_metres_per_unit)},
          {"beat_align", number_or_null(metrics.beat_align)},
          {"professional_beat_align", number_or_null(metrics.professional_beat_align)},
          {"dances", metrics.dances.size()},
          {"references", metrics.reference_count}};
}

json dances_json(const SetMetrics& metrics) {
  json dances = json::array();
  for (const DanceMetrics& d : metrics.dances)
    dances.push_back({{"name", d.name},
                      {"frames", d.frames},
                      {"time_error", finite_number(d.time_error)},
                      {"pose_error", finite_number(d.pose_error)},
                      {"beat_align", number_or_null(d.beat_align)},
                      {"professional_beat_align", number_or_null(d.professional_beat_align)}});
  return dances;
}

// A FID cell of the comparison: the value, "n/a" when not computed, "ill-def." when a dimension
// is constant in the reference.
std::string fid_cell(double value, const std::vector<int>& unscalable) {
  if (std::isnan(value)) return "n/a";
  if (!unscalable.empty()) return "ill-def.";
  return line("%.3f", value);
}

std::string number_cell(double value, const char* format = "%.3f") {
  return std::isfinite(value) ? line(format, value) : std::string("-");
}

}  // namespace

std::string format_set_json(const AmateurManifest& manifest, const SetMetrics& metrics, const EvalOptions& options,
                            const SetLabel& label) {
  const json report = {{"manifest", json_text(manifest.file.string())},
                       {"schema", manifest.schema},
                       {"alignment", label.alignment_key},
                       {"options", options_json(metrics, options)},
                       {"metrics", metrics_json(metrics)},
                       {"dances", dances_json(metrics)}};
  return report.dump(1) + "\n";
}

std::string format_comparison_table(std::span<const ComparisonRow> rows, const EvalOptions& options) {
  std::size_t width = 6;
  for (const ComparisonRow& row : rows) width = std::max(width, row.label.size());
  std::string out = line("%-*s %10s %10s %10s %10s %10s\n", static_cast<int>(width), "method", "TimeError", "PoseError",
                         "FID_k", "FID_g", "BeatAlign");
  for (const ComparisonRow& row : rows) {
    const SetMetrics& m = row.metrics;
    out += line("%-*s %10s %10s %10s %10s %10s\n", static_cast<int>(width), row.label.c_str(),
                number_cell(m.time_error).c_str(), number_cell(m.pose_error).c_str(),
                fid_cell(m.fid_k, m.fid_k_unscalable).c_str(),
                options.geometric ? fid_cell(m.fid_g, m.fid_g_unscalable).c_str() : "-", number_cell(m.beat_align, "%.4f").c_str());
  }
  out += "(" + pose_label(options) + " PoseError in skeleton units; TimeError in frames; FID_k " + kinetic_label(options) +
         ", " + option_name(options.fid_normalisation) + " norm; mean over " +
         (options.pooling == Pooling::Frames ? "frames" : "dances") + ")\n";
  return out;
}

std::string format_comparison_markdown(std::span<const ComparisonRow> rows, const EvalOptions& options) {
  std::string out = "| Methods | Time Error ↓ | Pose Error ↓ | FID_k ↓ | FID_g ↓ | Beat Align ↑ |\n"
                    "|---|---:|---:|---:|---:|---:|\n";
  for (const ComparisonRow& row : rows) {
    const SetMetrics& m = row.metrics;
    out += "| " + row.label + " | " + number_cell(m.time_error) + " | " + number_cell(m.pose_error) + " | " +
           fid_cell(m.fid_k, m.fid_k_unscalable) + " | " +
           (options.geometric ? fid_cell(m.fid_g, m.fid_g_unscalable) : std::string("-")) + " | " +
           number_cell(m.beat_align, "%.4f") + " |\n";
  }
  return out;
}

std::string format_comparison_json(const AmateurManifest& manifest, std::span<const ComparisonRow> rows,
                                   const EvalOptions& options) {
  json list = json::array();
  for (const ComparisonRow& row : rows)
    list.push_back({{"label", json_text(row.label)}, {"metrics", metrics_json(row.metrics)}, {"dances", dances_json(row.metrics)}});
  const json report = {{"manifest", json_text(manifest.file.string())},
                       {"schema", manifest.schema},
                       {"options", options_json(rows.empty() ? SetMetrics{} : rows.front().metrics, options)},
                       {"rows", list}};
  return report.dump(1) + "\n";
}

}  // namespace dancepro::eval
