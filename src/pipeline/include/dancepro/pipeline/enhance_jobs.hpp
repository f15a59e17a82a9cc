// Many dances through one Enhancer (`enhance --input DIR --music-dir DIR --out DIR`, or `--list`):
// which song goes with which dance, and running them on several threads with the models loaded
// once; a dance that fails is reported and the others go on.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dancepro/pipeline/enhance.hpp"
#include "dancepro/pipeline/enhance_outputs.hpp"

namespace dancepro::pipeline {

struct EnhanceJob {
  std::string name;  // the dance's file stem
  std::filesystem::path dance, song;
  double music_offset_s = 0;
  std::string problem;  // why it cannot run (no song found), or empty
};

// The song of a dance in `music_dir`: <stem>.EXT, else for AIST++ names (gBR_sBM_cAll_d04_mBR0_ch01,
// and their amateur copies …_ch01_3) the song id <mBR0>.EXT, for EXT in wav, flac, ogg, mp3,
// aiff, aif (lower case).
std::optional<std::filesystem::path> find_song(const std::filesystem::path& music_dir, const std::string& stem);

// Every *.bvh of `input_dir` (sorted by name), each with its song from `music_dir`.
std::vector<EnhanceJob> jobs_from_folders(const std::filesystem::path& input_dir, const std::filesystem::path& music_dir);

// A list file: one dance per line, `DANCE SONG [OFFSET_S]` separated by tabs (or, in a line
// without tabs, by spaces); blank lines and lines starting with # are skipped; relative paths are
// relative to the list's folder. Throws dancepro::Error("FILE:LINE: …") for a malformed line.
std::vector<EnhanceJob> jobs_from_list(const std::filesystem::path& list);

// What is written for each job in the output folder: <name>.bvh and <name>.alignment.npy always,
// and <name>.report.json, <name>.affinity.<format>, <name>.feedback.json on request.
struct BatchOutputs {
  std::filesystem::path folder;
  bool reports = false;
  std::string plot_format;  // "", "svg" or "png"
  int decimals = 6;
  bool feedbacks = false;
};
OutputPaths job_outputs(const BatchOutputs& outputs, const EnhanceJob& job);

struct JobOutcome {
  EnhanceJob job;
  bool ok = false;
  std::string error;     // the one-line message when not ok
  double seconds = 0;
  std::int64_t frames = 0;
  double fps = 0;
  RetimingSummary retiming;
  TimingSummary before, after;  // kinematic timing on the beats
};

// Runs the jobs on `workers` threads (each dance's own offset overrides options.music_offset_s);
// `done` is called once per job as it ends, one call at a time. Outcomes come back in job order.
std::vector<JobOutcome> run_jobs(const Enhancer& enhancer, std::span<const EnhanceJob> jobs,
                                 const EnhanceOptions& options, const BatchOutputs& outputs, const ReportContext& context,
                                 int workers, const std::function<void(const JobOutcome&)>& done);

// The table the tool prints after a batch.
std::string format_job_table(std::span<const JobOutcome> outcomes);

}  // namespace dancepro::pipeline
