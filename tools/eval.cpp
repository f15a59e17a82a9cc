// eval: the metrics of DESIGN §6.7 for the untouched amateur input of a set of dances — the
// reference an enhanced result is compared with, and the faithfulness check of `augment`.
//   eval --manifest FILE [--amateur-dir DIR] [--json OUT] [--per-dance]
//        [--pose-space root-centred|global] [--joints 20|21] [--pool dances|frames]
//        [--legacy-ee] [--norm reference|union|none] [--no-fid-g] [--fid-g-joints YAML]
//        [--joint-map PRESET|YAML] [--no-beat-align] [--ba-variant bailando|aist]
// (Evaluating an enhanced output needs the learned model and comes with `enhance`.)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <string>

#include "dancepro/audio/decode.hpp"
#include "dancepro/eval/amateur_manifest.hpp"
#include "dancepro/eval/dance_set.hpp"
#include "dancepro/eval/untouched_input.hpp"
#include "dancepro/eval/untouched_input_report.hpp"
#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"

int main(int argc, char** argv) {
  using namespace dancepro::eval;
  CLI::App app{"Metrics of the untouched amateur input against its professional dances (DESIGN §6.7): "
               "TimeError of the identity alignment against gt_index, PoseError at the same frame "
               "index, FID_k and FID_g of the amateur set against the distinct professional dances."};
  std::string manifest_path;
  std::string amateur_dir;
  std::string json_path;
  std::string smpl_roles_path;
  std::string joint_map;
  bool per_dance = false;
  bool legacy_ee = false;
  bool no_fid_g = false;
  bool no_beat_align = false;
  int joints = 20;
  UntouchedInputOptions options;
  app.add_option("--manifest", manifest_path,
                 "manifest in the schema of ../shared/data/amateur_val/manifest.json")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--amateur-dir", amateur_dir, "folder of the amateur BVHs (default: the manifest's folder)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--json", json_path, "also write the report, with every option used, as JSON");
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
                 "joint map of the dances' skeleton: a preset (aistpp, cmu, mixamo, smpl24) or a YAML "
                 "file (default: the first preset that fits)");
  app.add_option("--fid-g-joints", smpl_roles_path,
                 "YAML map of the 24 SMPL joints to canonical roles (default: "
                 "configs/eval/fid_g_joints.yaml)")
      ->check(CLI::ExistingFile);
  app.set_version_flag("--version", DANCEPRO_VERSION);

  return dancepro::io::run_tool(app, argc, argv, [&] {
    options.pose_include_root = joints == 21;
    options.kinetic.legacy_energy_expenditure = legacy_ee;
    options.geometric = !no_fid_g;
    if (!smpl_roles_path.empty()) options.smpl_roles = read_smpl_roles(smpl_roles_path);

    const AmateurManifest manifest = read_amateur_manifest(manifest_path, amateur_dir);
    const DanceSetOptions set_options{.joint_map = joint_map,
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
    const UntouchedInputMetrics metrics =
        about_the_manifest([&] { return evaluate_untouched_input(load_dance_set(manifest, set_options), options); });
    if (!json_path.empty()) {
      const std::string report = about_the_manifest([&] { return format_untouched_input_json(manifest, metrics, options); });
      dancepro::io::write_file_atomically(json_path, report);
    }
    std::fputs(format_untouched_input_table(manifest, metrics, options, per_dance).c_str(), stdout);
    return 0;
  });
}
