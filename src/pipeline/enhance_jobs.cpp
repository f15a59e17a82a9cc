#include "dancepro/pipeline/enhance_jobs.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "dancepro/io/error.hpp"
#include "dancepro/io/parallel_for.hpp"

namespace dancepro::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 6> kSongExtensions = {".wav", ".flac", ".ogg", ".mp3", ".aiff", ".aif"};

// The AIST++ song id in a dance's name: the field m + two capitals + a digit
// (gBR_sBM_cAll_d04_mBR0_ch01 and its amateur copies gBR_…_ch01_3 → mBR0), or "".
std::string aistpp_song_field(const std::string& stem) {
  std::stringstream fields(stem);
  for (std::string field; std::getline(fields, field, '_');)
    if (field.size() == 4 && field[0] == 'm' && std::isupper(static_cast<unsigned char>(field[1])) &&
        std::isupper(static_cast<unsigned char>(field[2])) && std::isdigit(static_cast<unsigned char>(field[3])))
      return field;
  return "";
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  if (line.find('\t') != std::string::npos) {
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, '\t');)
      if (!field.empty()) fields.push_back(field);
  } else {
    std::stringstream in(line);
    for (std::string field; in >> field;) fields.push_back(field);
  }
  return fields;
}

}  // namespace

std::optional<fs::path> find_song(const fs::path& music_dir, const std::string& stem) {
  for (const std::string& name : {stem, aistpp_song_field(stem)}) {
    if (name.empty()) continue;
    for (const char* extension : kSongExtensions) {
      const fs::path candidate = music_dir / (name + extension);
      if (fs::is_regular_file(candidate)) return candidate;
    }
  }
  return std::nullopt;
}

std::vector<EnhanceJob> jobs_from_folders(const fs::path& input_dir, const fs::path& music_dir) {
  if (!fs::is_directory(input_dir)) throw Error(input_dir.string(), "not a folder");
  if (!fs::is_directory(music_dir)) throw Error(music_dir.string(), "not a folder");
  std::vector<fs::path> dances;
  for (const auto& entry : fs::directory_iterator(input_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") dances.push_back(entry.path());
  std::sort(dances.begin(), dances.end());
  if (dances.empty()) throw Error(input_dir.string(), "holds no .bvh file");
  std::vector<EnhanceJob> jobs;
  for (const fs::path& dance : dances) {
    EnhanceJob job{dance.stem().string(), dance, {}, 0, ""};
    if (const auto song = find_song(music_dir, job.name)) {
      job.song = *song;
    } else {
      job.problem = "no song for it in " + music_dir.string() + " (" + job.name + ".wav|.mp3|…, or its AIST++ song id)";
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<EnhanceJob> jobs_from_list(const fs::path& list) {
  std::ifstream in(list);
  if (!in) throw Error(list.string(), "cannot open the list");
  const fs::path base = list.parent_path();
  std::vector<EnhanceJob> jobs;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() < 2 || fields.size() > 3)
      throw Error(list.string(), number, "expected DANCE SONG [OFFSET_S], got " + std::to_string(fields.size()) + " fields");
    EnhanceJob job;
    job.dance = fs::path(fields[0]).is_absolute() ? fs::path(fields[0]) : base / fields[0];
    job.song = fs::path(fields[1]).is_absolute() ? fs::path(fields[1]) : base / fields[1];
    job.name = job.dance.stem().string();
    if (fields.size() == 3) {
      char* end = nullptr;
      job.music_offset_s = std::strtod(fields[2].c_str(), &end);
      if (end == fields[2].c_str() || *end != '\0' || !(job.music_offset_s >= 0))
        throw Error(list.string(), number, "offset '" + fields[2] + "': expected seconds ≥ 0");
    }
    if (std::any_of(jobs.begin(), jobs.end(), [&](const EnhanceJob& j) { return j.name == job.name; }))
      throw Error(list.string(), number, "a second dance named '" + job.name + "' (outputs are named after the dance)");
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) throw Error(list.string(), "lists no dance");
  return jobs;
}

OutputPaths job_outputs(const BatchOutputs& outputs, const EnhanceJob& job) {
  OutputPaths paths;
  paths.bvh = outputs.folder / (job.name + ".bvh");
  paths.alignment = outputs.folder / (job.name + ".alignment.npy");
  if (outputs.reports) paths.report = outputs.folder / (job.name + ".report.json");
  if (!outputs.plot_format.empty()) paths.plot = outputs.folder / (job.name + ".affinity." + outputs.plot_format);
  if (outputs.feedbacks) paths.feedback = outputs.folder / (job.name + ".feedback.json");
  paths.decimals = outputs.decimals;
  return paths;
}

std::vector<JobOutcome> run_jobs(const Enhancer& enhancer, std::span<const EnhanceJob> jobs,
                                 const EnhanceOptions& options, const BatchOutputs& outputs, const ReportContext& context,
                                 int workers, const std::function<void(const JobOutcome&)>& done) {
  std::vector<JobOutcome> outcomes(jobs.size());
  std::mutex report;
  // Each job catches its own failure: the batch goes on and the table reports it.
  io::parallel_for(jobs.size(), workers, [&](std::size_t i) {
    const EnhanceJob& job = jobs[i];
    JobOutcome& outcome = outcomes[i];
    outcome.job = job;
    const auto start = std::chrono::steady_clock::now();
    try {
      if (!job.problem.empty()) throw Error(job.dance.string(), job.problem);
      EnhanceOptions own = options;
      own.music_offset_s = job.music_offset_s;
      const EnhanceResult result =
          enhance_to_files(enhancer, job.dance, job.song, own, job_outputs(outputs, job), context).result;
      outcome.ok = true;
      outcome.frames = result.bvh.frame_count;
      outcome.fps = result.bvh.fps();
      outcome.retiming = retiming_summary(result);
      outcome.before = summarize_timing(result.beats, TimingColumn::Before);
      outcome.after = summarize_timing(result.beats, TimingColumn::After);
    } catch (const Error& e) {
      outcome.error = e.file().empty() ? e.message()
                                       : e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.message();
    } catch (const std::exception& e) {
      outcome.error = job.dance.string() + ": internal error: " + e.what();
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::lock_guard lock(report);
    done(outcome);
  });
  return outcomes;
}

std::string format_job_table(std::span<const JobOutcome> outcomes) {
  std::size_t width = 5;
  for (const JobOutcome& o : outcomes) width = std::max(width, o.job.name.size());
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %7s %7s %8s %10s %16s\n", static_cast<int>(width), "dance", "frames", "fps",
                "seconds", "shift fr.", "beats ms (b->a)");
  out += line;
  int failed = 0;
  double seconds = 0;
  for (const JobOutcome& o : outcomes) {
    seconds += o.seconds;
    if (!o.ok) {
      ++failed;
      std::snprintf(line, sizeof line, "%-*s  failed: %s\n", static_cast<int>(width), o.job.name.c_str(), o.error.c_str());
    } else {
      std::snprintf(line, sizeof line, "%-*s %7lld %7.3g %8.2f %10.1f %7.0f -> %-6.0f\n", static_cast<int>(width),
                    o.job.name.c_str(), static_cast<long long>(o.frames), o.fps, o.seconds,
                    o.retiming.mean_shift_frames, o.before.mean_abs_ms, o.after.mean_abs_ms);
    }
    out += line;
  }
  std::snprintf(line, sizeof line, "%zu dances: %zu written, %d failed; %.1f s of work\n", outcomes.size(),
                outcomes.size() - static_cast<std::size_t>(failed), failed, seconds);
  out += line;
  return out;
}

}  // namespace dancepro::pipeline
