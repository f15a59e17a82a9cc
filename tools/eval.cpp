// eval: the metrics of DESIGN §6.7 for a set of amateur dances against their professionals — the
// untouched input (the reference an enhanced result is compared with, and the faithfulness check
// of `augment`), and what `enhance` made of it, side by side in the paper's Table 2 layout.
//   eval --manifest FILE [--amateur-dir DIR] [--pred DIR | --model DIR [--mode …]] [--json OUT]
//        [--markdown OUT] [--per-dance] [--pose-space root-centred|global] [--joints 20|21]
//        [--pool dances|frames] [--legacy-ee] [--norm reference|union|none] [--no-fid-g]
//        [--fid-g-joints YAML] [--joint-map PRESET|YAML] [--no-beat-align] [--ba-variant bailando|aist]
//        [--feedback DIR]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "dancepro/audio/decode.hpp"
#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/eval/position_set.hpp"
#include "dancepro/eval/set_metrics.hpp"
#include "dancepro/eval/set_report.hpp"
#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/motion/joint_map.hpp"
#ifdef DANCEPRO_TOOL_WITH_TORCH
#include "dancepro/nn/device.hpp"
#include "dancepro/pipeline/enhance.hpp"
#include "dancepro/pipeline/enhance_set.hpp"
#include "dancepro/pipeline/feedback_set.hpp"
#endif

namespace {

using namespace dancepro::eval;

// What the rows beside the untouched input come from.
struct Predictions {
  std::string pred_dir;   // enhance's outputs
  std::string model_dir;  // run the pipeline here
  std::string mode = "full";
  double band_s = 0;
  std::string facing = "auto";
  int jobs = 1;
  int threads = 0;
};

// The set as `enhance` made it, and its label.
std::pair<PositionSet, SetLabel> predicted_set(const Predictions& p, const AmateurManifest& manifest, const PositionSet& input) {
  SetLabel label;
  label.alignment = "the predicted alignment (per music frame, the amateur frame shown); poses in music time";
  label.alignment_key = "predicted";
  if (!p.pred_dir.empty()) {
    label.name = "enhanced (" + p.pred_dir + ")";
    return {with_predictions(input, p.pred_dir), label};
  }
#ifdef DANCEPRO_TOOL_WITH_TORCH
  using namespace dancepro::pipeline;
  EnhanceOptions options;
  options.mode = parse_mode(p.mode);
  options.band_s = p.band_s;
  options.rig.facing = p.facing;
  const c10::Device device(c10::kCPU);
  dancepro::nn::set_torch_threads(std::max(1, dancepro::io::resolve_threads(p.threads) / p.jobs));
  const Enhancer enhancer(
      load_models(p.model_dir, needs_alignment(options.mode), needs_enhancement(options.mode), device), device);
  char band[48] = "";
  if (p.band_s > 0) std::snprintf(band, sizeof band, ", --band %g", p.band_s);
  const std::string facing = p.facing == "auto" ? "" : ", --facing " + p.facing;
  label.name = "enhanced by " + p.model_dir + " (--mode " + p.mode + band + facing + ")";
  if (options.mode == EnhanceMode::Spatial) label.alignment = "identity; the enhancement network only";
  return {enhance_set(enhancer, manifest, input, options, p.jobs), label};
#else
  (void)manifest;
  (void)input;
  throw dancepro::Error("--model needs a build with LibTorch (this eval was built without it); use enhance, then --pred DIR");
#endif
}

// `--feedback DIR`: the dancer's feedback for every dance (pipeline/feedback_set.hpp).
void write_feedback(const std::string& dir, const AmateurManifest& manifest, const PositionSet& input,
                    const PositionSet& enhanced, const Predictions& p) {
#ifdef DANCEPRO_TOOL_WITH_TORCH
  const bool has_path = !p.pred_dir.empty() || dancepro::pipeline::needs_alignment(dancepro::pipeline::parse_mode(p.mode));
  dancepro::pipeline::write_set_feedback(dir, manifest, dancepro::pipeline::set_feedback(input, enhanced, has_path));
  std::printf("\nfeedback for %zu dances: %s (and feedback_set.json)\n", manifest.dances.size(), dir.c_str());
#else
  (void)dir, (void)manifest, (void)input, (void)enhanced, (void)p;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Metrics of a set of amateur dances against their professional dances (DESIGN §6.7): TimeError "
               "of the alignment against gt_index, PoseError in music time, FID_k and FID_g against the distinct "
               "professional dances, Beat Align Score — for the untouched input and, with --pred or --model, for "
               "what enhance made of it, side by side (the paper's Table 2)."};
  Predictions predictions;
  std::string markdown_path;
  std::string manifest_path;
  std::string amateur_dir;
  std::string json_path;
  std::string smpl_roles_path;
  std::string joint_map;
  bool per_dance = false;
  bool legacy_ee = false;
  bool no_fid_g = false;
  bool no_beat_align = false;
  std::string feedback_dir;
  int joints = 20;
  EvalOptions options;
  app.add_option("--manifest", manifest_path,
                 "manifest in the schema of ../shared/data/amateur_val/manifest.json")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--amateur-dir", amateur_dir, "folder of the amateur BVHs (default: the manifest's folder)")
      ->check(CLI::ExistingDirectory);
  CLI::Option* pred = app.add_option("--pred", predictions.pred_dir,
                                     "enhance's outputs for the manifest's dances: DIR/NAME.bvh and DIR/NAME.alignment.npy")
                          ->check(CLI::ExistingDirectory);
  CLI::Option* model = app.add_option("--model", predictions.model_dir,
                                      "run the pipeline with the models in DIR (align.safetensors, enhance.safetensors) "
                                      "on every dance, in memory")
                           ->check(CLI::ExistingDirectory);
  pred->excludes(model);
  app.add_option("--mode", predictions.mode, "with --model: full | align | spatial")
      ->check(CLI::IsMember({"full", "align", "spatial"}))
      ->capture_default_str();
  app.add_option("--band", predictions.band_s, "with --model: as enhance --band (seconds; 0: the authors' free DTW)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--facing", predictions.facing,
                 "with --model: as enhance --facing (z: no dance is turned, as the training code reads them)")
      ->capture_default_str();
  app.add_option("--jobs", predictions.jobs, "with --model: dances at a time")->check(CLI::Range(1, 256));
  app.add_option("--threads", predictions.threads, "with --model: CPU threads in all (default: all cores)");
  app.add_option("--json", json_path, "also write the report, with every option used, as JSON");
  app.add_option("--markdown", markdown_path, "with --pred or --model: also write the comparison as a Markdown table");
  app.add_flag("--per-dance", per_dance, "print one line per dance before the summary");
  app.add_option("--pose-space", options.pose_space, "PoseError positions")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, PoseSpace>{{"root-centred", PoseSpace::RootCentred}, {"global", PoseSpace::Global}}));
  app.add_option("--joints", joints, "PoseError joints: 20 non-root canonical joints, or 21 with the root")
      ->check(CLI::IsMember({20, 21}));
  app.add_option("--pool", options.pooling, "TE/PE aggregation: mean over dances, or over all frames")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Pooling>{{"dances", Pooling::PerDance}, {"frames", Pooling::Frames}}));
  app.add_flag("--legacy-ee", legacy_ee, "FID_k with the public code's unfixed energy-expenditure term (§6.4)");
  app.add_option("--norm", options.fid_normalisation, "FID feature normalisation statistics")
      ->transform(CLI::CheckedTransformer(std::map<std::string, FeatureNormalisation>{
          {"reference", FeatureNormalisation::Reference},
          {"union", FeatureNormalisation::Union},
          {"none", FeatureNormalisation::None}}));
  app.add_flag("--no-fid-g", no_fid_g, "skip FID_g");
  app.add_flag("--no-beat-align", no_beat_align,
               "skip the Beat Align Score (which decodes each song; off in a build without a decoder)");
  app.add_option("--ba-variant", options.beat_align, "Beat Align Score definition (DESIGN §6.6)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, BeatAlignVariant>{
          {"bailando", BeatAlignVariant::Bailando}, {"aist", BeatAlignVariant::Aist}}));
  app.add_option("--joint-map", joint_map,
                 "joint map of the dances' skeleton: a preset (" + dancepro::motion::joint_map_preset_list() + ") or a YAML "
                 "file (default: the first preset that fits)");
  app.add_option("--fid-g-joints", smpl_roles_path,
                 "YAML map of the 24 SMPL joints to canonical roles (default: "
                 "configs/eval/fid_g_joints.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--feedback", feedback_dir,
                 "with --pred or --model: also write DIR/NAME.feedback.json for every dance (the dancer's timing per "
                 "beat and amplitude per limb, docs/feedback.md) and DIR/feedback_set.json");
  app.set_version_flag("--version", DANCEPRO_VERSION);

  return dancepro::io::run_tool(app, argc, argv, [&] {
    options.pose_include_root = joints == 21;
    options.kinetic.legacy_energy_expenditure = legacy_ee;
    options.geometric = !no_fid_g;
    if (!smpl_roles_path.empty()) options.smpl_roles = read_smpl_roles(smpl_roles_path);
    if (!feedback_dir.empty()) {
#ifndef DANCEPRO_TOOL_WITH_TORCH
      throw dancepro::Error("--feedback needs a build with LibTorch (this eval was built without it)");
#endif
      if (!*pred && !*model) throw dancepro::Error("--feedback tells what enhance made: give --pred DIR or --model DIR");
      if (no_beat_align || !dancepro::audio::have_decoder())
        throw dancepro::Error("--feedback needs the songs' beats: drop --no-beat-align (and build with an audio decoder)");
      if (std::filesystem::exists(feedback_dir) && !std::filesystem::is_directory(feedback_dir))
        throw dancepro::Error(feedback_dir, "--feedback: is not a folder");
    }

    const AmateurManifest manifest = read_amateur_manifest(manifest_path, amateur_dir);
    const PositionSetOptions set_options{.joint_map = joint_map,
                                         .music_beats = !no_beat_align && dancepro::audio::have_decoder()};
    // Errors about one dance name its file; one about the set as a whole names the manifest.
    const auto about_the_manifest = [&](auto&& compute) {
      try {
        return compute();
      } catch (const dancepro::Error& e) {
        if (!e.file().empty()) throw;
        throw dancepro::Error(manifest_path, e.message());
      }
    };
    const PositionSet input = about_the_manifest([&] { return load_position_set(manifest, set_options); });
    const SetMetrics untouched = about_the_manifest([&] { return evaluate_set(input, options); });
    if (!*pred && !*model) {
      if (!markdown_path.empty()) throw dancepro::Error("--markdown compares rows: give --pred DIR or --model DIR");
      if (!json_path.empty()) {
        const std::string report = about_the_manifest([&] { return format_set_json(manifest, untouched, options); });
        dancepro::io::write_file_atomically(json_path, report);
      }
      std::fputs(format_set_table(manifest, untouched, options, per_dance).c_str(), stdout);
      return 0;
    }
    const auto [enhanced_set, label] = predicted_set(predictions, manifest, input);
    const SetMetrics enhanced = about_the_manifest([&] { return evaluate_set(enhanced_set, options); });
    const ComparisonRow rows[] = {{"Input", untouched}, {"Enhanced", enhanced}};
    if (!json_path.empty()) {
      const std::string report = about_the_manifest([&] { return format_comparison_json(manifest, rows, options); });
      dancepro::io::write_file_atomically(json_path, report);
    }
    if (!markdown_path.empty()) dancepro::io::write_file_atomically(markdown_path, format_comparison_markdown(rows, options));
    std::fputs(format_set_table(manifest, enhanced, options, per_dance, label).c_str(), stdout);
    std::fputs(("\n" + format_comparison_table(rows, options)).c_str(), stdout);
    if (!feedback_dir.empty())
      about_the_manifest([&] { write_feedback(feedback_dir, manifest, input, enhanced_set, predictions); });
    return 0;
  });
}
