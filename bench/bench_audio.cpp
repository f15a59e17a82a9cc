// Timings of the audio front end on one song, stage by stage, on one thread: each stage runs
// once to warm up (FFTW plans, page cache, allocator), then --repeat times; min / median / max
// are printed in milliseconds of the thread's CPU time (robust on a shared machine) with the
// median wall time beside it. Baselines: DESIGN §7 (librosa 0.10.2 on this machine type).
//
//   bench_audio [--song FILE] [--stage decode|mel_db|onset_beats|all] [--preset exact|official]
//               [--repeat N]
//
// Default song: ../shared/data/aistpp/music/mBR0.mp3 (54 s, 44.1 kHz), relative to the checkout.
// mel_db is mel + dB from decoded samples (for the official preset plus its clip normalisation,
// as DESIGN §7's baseline); onset_beats is onset strength + beat tracking from that dB.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"

namespace {

using namespace dancepro;

double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void time_stage(const std::string& label, int repeat, const std::function<void()>& run) {
  run();
  std::vector<double> cpu, wall;
  for (int i = 0; i < repeat; ++i) {
    const double cpu_start = thread_ms();
    const auto wall_start = std::chrono::steady_clock::now();
    run();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count());
    cpu.push_back(thread_ms() - cpu_start);
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  std::printf("%-22s cpu min %7.2f  median %7.2f  max %7.2f ms | wall median %7.2f ms (%d runs)\n",
              label.c_str(), cpu.front(), cpu[cpu.size() / 2], cpu.back(), wall[wall.size() / 2], repeat);
}

struct Arguments {
  std::string song = "../shared/data/aistpp/music/mBR0.mp3";
  std::string stage = "all";
  std::string preset = "exact";
  int repeat = 20;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw Error(flag + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--song") a.song = value;
    else if (flag == "--stage") a.stage = value;
    else if (flag == "--preset") a.preset = value;
    else if (flag == "--repeat") a.repeat = std::max(1, std::atoi(value.c_str()));
    else throw Error(flag + ": unknown option");
  }
  if (a.stage != "decode" && a.stage != "mel_db" && a.stage != "onset_beats" && a.stage != "all")
    throw Error("--stage must be decode, mel_db, onset_beats or all");
  return a;
}

void run(const Arguments& a) {
  const audio::FeaturePreset preset = audio::load_feature_preset(a.preset);
  const bool all = a.stage == "all";
  if (all || a.stage == "decode") time_stage("decode", a.repeat, [&] { audio::decode_audio(a.song); });
  const audio::Audio song = audio::decode_audio(a.song);
  std::printf("%s: %zu samples at %g Hz, preset %s\n", a.song.c_str(), song.samples.size(),
              song.sample_rate, preset.name.c_str());
  const bool normalise = preset.clip.rule == "authors";
  if (all || a.stage == "mel_db")
    time_stage(normalise ? "mel + dB + norm" : "mel + dB", a.repeat, [&] {
      audio::Spectrogram db = audio::preset_db(audio::preset_mel(song, preset), preset);
      if (normalise) db = audio::normalize_clip(db);
    });
  if (all || a.stage == "onset_beats") {
    const audio::Spectrogram db = audio::preset_db(audio::preset_mel(song, preset), preset);
    audio::BeatTrack beats;
    time_stage("onset + beats", a.repeat,
               [&] { beats = audio::preset_beats(audio::preset_onset(db, preset), preset); });
    std::printf("%zu beats at %.2f bpm\n", beats.beat_frames.size(), beats.tempo_bpm);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    run(parse(argc, argv));
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
