// enhance: the main job — a dancer's BVH and a song in, the dance aligned to the song and its
// amplitude restored, written on the dancer's own skeleton (pipeline/enhance.hpp).
//
//   enhance --dance a.bvh --music a.wav [--out b.bvh] [--mode full|align|spatial] …
//   enhance --input DIR --music-dir DIR --out DIR [--jobs N] …     (many dances)
//   enhance --list PAIRS.txt --out DIR …                           (dance/song pairs)
#include <CLI/CLI.hpp>

#include <torch/torch.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "dancepro/io/error.hpp"
#include "dancepro/io/progress.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/pipeline/affinity_plot.hpp"
#include "dancepro/pipeline/enhance.hpp"
#include "dancepro/pipeline/enhance_jobs.hpp"
#include "dancepro/pipeline/enhance_outputs.hpp"
#include "dancepro/pipeline/enhance_report.hpp"

namespace {

namespace fs = std::filesystem;
using namespace dancepro;
using namespace dancepro::pipeline;

// Exit code of a batch in which some dances failed (the others were written).
constexpr int kExitSomeFailed = 3;

constexpr const char* kFooter = R"(Lengths: the dance decides. The song is taken from --music-offset (seconds, rounded to the nearest
1/60 s) for the dance's duration; it must last that long (to within one frame), else the dance is not
enhanced. The output has the input's frame count, frame time, hierarchy, names, offsets, channel order
and Euler orders; joints outside the 21 the networks know (fingers, extra spine or toe joints, props)
keep their own rotations, retimed with the rest. A capture at another rate (24, 30, 50, 120 fps, …) is
resampled to the networks' 60 fps and written back at its own rate.

Modes: full (timing and amplitude), align (timing only: the input's poses retimed to the song),
spatial (amplitude only, the input's timing).

Skeletons: --skeleton auto picks the preset that finds most of the canonical joints (PRESETS;
configs/skeletons/); tips that are only End Sites, and a missing toe, hand tip, spine or neck joint,
are supplied and reported (docs/skeletons.md). Z-up files and any units work, and a dancer facing
another way than AIST++'s (+z) is turned to face +z for the networks and back for the output:
--up, --units and --facing override what is detected.

Many dances: --input DIR --music-dir DIR pairs each DIR/NAME.bvh with NAME.wav|flac|ogg|mp3 (or, for
AIST++ names, the song id: gBR_..._mBR0_ch01 -> mBR0.mp3); --list FILE takes lines "DANCE SONG
[OFFSET_S]". Each dance writes OUT/NAME.bvh and OUT/NAME.alignment.npy (and NAME.report.json with
--reports, NAME.affinity.svg|png with --plots, NAME.feedback.json with --feedbacks). A dance that fails
is reported and skipped.

Feedback for the dancer (--feedback, --feedback-plot; docs/feedback.md): per music beat how many ms
early (-) or late (+) the dance was before enhancement (from the alignment path) and after it (the
output's kinematic beats), the worst passages, and per limb and beat how much larger the enhanced
movement is than the dancer's (a ratio, 1 = the same).

Exit codes: 0 every output written; 2 bad input (nothing written); 3 some dances of a batch failed.)";

struct Request {
  std::string dance, music, input, music_dir, list, out, model_dir;
  std::string mode = "full", preset, device = "cpu";
  std::string alignment_out, report, plot, plots, feedback, feedback_plot;
  bool reports = false, feedbacks = false;
  EnhanceOptions options;
  int threads = 0, jobs = 1, decimals = 6;
};

Enhancer make_enhancer(const Request& r, const c10::Device& device) {
  const fs::path dir = r.model_dir.empty() ? default_model_dir() : fs::path(r.model_dir);
  Models models = load_models(dir, needs_alignment(r.options.mode), needs_enhancement(r.options.mode), device);
  if (!r.preset.empty() && r.preset != models.music_preset)
    throw Error("--preset " + r.preset + ": the alignment network was trained on the " + models.music_preset +
                " preset's music features, and takes no other (train a model on " + r.preset + " features to use them)");
  return Enhancer(std::move(models), device);
}

int enhance_one(const Request& r, const Enhancer& enhancer, const ReportContext& base) {
  OutputPaths paths;
  paths.bvh = r.out.empty() ? default_output_path(r.dance) : fs::path(r.out);
  paths.alignment = r.alignment_out;
  paths.report = r.report;
  paths.plot = r.plot;
  paths.feedback = r.feedback;
  paths.feedback_plot = r.feedback_plot;
  paths.decimals = r.decimals;
  // One dance decodes on this thread alone: the decoder's own notes may be silenced (one `error:`).
  const WrittenResult written = enhance_to_files(enhancer, r.dance, r.music, r.options, paths, base, {.quiet = true});
  std::fputs(enhance_summary(written.context, written.result).c_str(), stdout);
  return 0;
}

int enhance_many(const Request& r, const Enhancer& enhancer, const ReportContext& context) {
  if (r.out.empty()) throw Error("--out DIR: a batch needs an output folder");
  const std::vector<EnhanceJob> jobs = r.list.empty() ? jobs_from_folders(r.input, r.music_dir) : jobs_from_list(r.list);
  BatchOutputs outputs{r.out, r.reports, r.plots, r.decimals, r.feedbacks};
  if (!outputs.plot_format.empty() && outputs.plot_format != "svg" && outputs.plot_format != "png")
    throw Error("--plots: expected svg or png, got '" + outputs.plot_format + "'");
  if (!r.input.empty() && fs::exists(r.out) && fs::equivalent(r.input, r.out))
    throw Error(r.out, "is the input folder; outputs are named like the inputs and never overwrite them");
  fs::create_directories(r.out);
  io::Progress bar("enhance", static_cast<std::int64_t>(jobs.size()), "dances");
  int failed = 0;
  const std::vector<JobOutcome> outcomes =
      run_jobs(enhancer, jobs, r.options, outputs, context, r.jobs, [&](const JobOutcome& outcome) {
        if (!outcome.ok) {
          ++failed;
          std::fprintf(stderr, "\nerror: %s\n", outcome.error.c_str());
        }
        bar.advance();
      });
  bar.finish();
  std::fputs(format_job_table(outcomes).c_str(), stdout);
  if (failed == static_cast<int>(outcomes.size())) return io::kExitBadInput;
  return failed > 0 ? kExitSomeFailed : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Enhance a dance: align it to its music and restore the amplitude of its movement with the "
               "learned networks (Zhou et al., CVM 2023), written on the dancer's own skeleton."};
  std::string footer = kFooter;
  footer.replace(footer.find("PRESETS"), 7, dancepro::motion::joint_map_preset_list());
  app.footer(footer);
  Request r;
  app.add_option("--dance", r.dance, "the dance (BVH)")->check(CLI::ExistingFile);
  app.add_option("--music", r.music, "its song (WAV, FLAC, Ogg, MP3)")->check(CLI::ExistingFile);
  app.add_option("--out", r.out, "the output BVH (default: DANCE.enhanced.bvh beside it); with --input/--list, a folder");
  app.add_option("--input", r.input, "many dances: a folder of BVH files")->check(CLI::ExistingDirectory);
  app.add_option("--music-dir", r.music_dir, "with --input: the folder of their songs")->check(CLI::ExistingDirectory);
  app.add_option("--list", r.list, "many dances: a file of lines DANCE SONG [OFFSET_S]")->check(CLI::ExistingFile);
  app.add_option("--model", r.model_dir, "folder with align.safetensors and enhance.safetensors (default: the shipped data/models)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--mode", r.mode, mode_names(" | ", " | "))->capture_default_str();
  app.add_option("--preset", r.preset, "music features: exact | official (default: the preset the model was trained on)");
  app.add_option("--music-offset", r.options.music_offset_s, "where in the song the dance starts, in seconds")
      ->capture_default_str();
  app.add_option("--skeleton", r.options.rig.skeleton, "joint map: auto, a preset name, or MAP.yaml")->capture_default_str();
  app.add_option("--up", r.options.rig.up, "the file's up axis: auto, y, z, x, -y, -z, -x")->capture_default_str();
  app.add_option("--units", r.options.rig.units, "the file's units: auto, m, cm, mm, in, ft")->capture_default_str();
  app.add_option("--facing", r.options.rig.facing,
                 "the file's axis the dancer faces: auto, z, -z, x, -x, y, -y (the networks see the dancer facing +z)")
      ->capture_default_str();
  app.add_option("--band", r.options.band_s,
                 "seconds the alignment may move a frame from where it is danced (a band of DTW; 0: unlimited)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_flag("--foot-lock", r.options.foot_lock, "foot-skate cleanup: hold the feet where they stand");
  app.add_option("--alignment-out", r.alignment_out, "also write F.npy: per output frame, the fractional input frame it shows");
  app.add_option("--report", r.report, "also write F.json: inputs, models, settings, skeleton, timings, beats");
  app.add_option("--plot", r.plot, "also write F.svg or F.png: the affinity with the DTW path");
  app.add_option("--feedback", r.feedback, "also write F.json: the dancer's timing per beat and amplitude per limb");
  app.add_option("--feedback-plot", r.feedback_plot, "also write F.svg: the feedback as one timeline");
  app.add_flag("--reports", r.reports, "batch: also write NAME.report.json");
  app.add_flag("--feedbacks", r.feedbacks, "batch: also write NAME.feedback.json");
  app.add_option("--plots", r.plots, "batch: also write NAME.affinity.FORMAT (svg or png)");
  app.add_option("--decimals", r.decimals, "digits after the point in the output's MOTION values")
      ->check(CLI::Range(0, 17))->capture_default_str();
  app.add_option("--device", r.device, "cpu, cuda or cuda:N")->capture_default_str();
  app.add_option("--threads", r.threads, "CPU threads for the networks (default: all cores)");
  app.add_option("--jobs", r.jobs, "batch: dances at a time")->check(CLI::Range(1, 256))->capture_default_str();
  app.set_version_flag("--version", DANCEPRO_VERSION);

  return io::run_tool(app, argc, argv, [&] {
    const bool single = !r.dance.empty() || !r.music.empty();
    const bool batch = !r.input.empty() || !r.list.empty();
    if (single == batch)
      throw Error("give --dance FILE --music FILE for one dance, or --input DIR --music-dir DIR (or --list FILE) --out DIR");
    if (single && (r.dance.empty() || r.music.empty())) throw Error("one dance needs both --dance and --music");
    if (!r.input.empty() && (r.music_dir.empty() || !r.list.empty()))
      throw Error("--input DIR needs --music-dir DIR (and no --list)");
    if (single && (r.reports || !r.plots.empty() || r.feedbacks))
      throw Error("--reports, --plots and --feedbacks are for batches; use --report F, --plot F and --feedback F");
    if (batch && (!r.alignment_out.empty() || !r.report.empty() || !r.plot.empty() || !r.feedback.empty() ||
                  !r.feedback_plot.empty()))
      throw Error("--alignment-out, --report, --plot, --feedback and --feedback-plot are for one dance; a batch writes "
                  "NAME.alignment.npy (and --reports, --plots, --feedbacks)");
    r.options.mode = parse_mode(r.mode);
    const c10::Device device = nn::parse_device(r.device);
    // A batch shares the cores among its dances at a time.
    const int threads = nn::set_torch_threads(std::max(1, io::resolve_threads(r.threads) / (batch ? r.jobs : 1)));
    const Enhancer enhancer = make_enhancer(r, device);
    ReportContext context;
    context.device = r.device;
    context.threads = threads;
    return single ? enhance_one(r, enhancer, context) : enhance_many(r, enhancer, context);
  });
}
