// features — the front end's outputs as .npy files, for researchers who work in numpy.
//
//   features --music SONG --preset exact|official|PRESET.yaml --kind KIND --out FILE.npy
//            [--fps 60] [--frames F] [--set key=value ...]
//
// Music kinds (DESIGN §5.2, §9): mel (power), db, norm (db normalised over the song), clip (the
// music encoder's input for a dance of --frames F frames), written as float32 frames × bands;
// onset, float32 (frames,); beats, int64 frame indices. Bad input prints one line
// `error: FILE: …`, exits 2 and writes nothing.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/io/tool.hpp"

namespace {

using namespace dancepro;

struct MusicRequest {
  std::string song;
  std::string preset = "exact";
  std::vector<std::string> overrides;
  std::string kind = "mel";
  double fps = 0;            // 0: the preset's
  std::int64_t frames = 0;   // for kind "clip"
  std::string out;
};

void write_frames_by_bands(const std::string& out, const audio::Spectrogram& s) {
  // Column-major bands × frames is C-order frames × bands.
  const std::int64_t shape[] = {s.cols(), s.rows()};
  io::write_npy(out, io::DType::Float32, shape, s.data());
}

// Computes the requested kind from the decoded song and writes it.
void compute_and_write(const audio::Audio& song, const audio::FeaturePreset& preset,
                       const MusicRequest& r) {
  if (r.kind == "clip") {
    const audio::Spectrogram clip = audio::music_features_for_dance(song, preset, r.frames);
    write_frames_by_bands(r.out, clip);
    std::printf("%s: %lld frames x %lld bands (%s, clip) -> %s\n", r.song.c_str(),
                static_cast<long long>(clip.cols()), static_cast<long long>(clip.rows()),
                preset.name.c_str(), r.out.c_str());
    return;
  }
  const audio::Spectrogram mel = audio::preset_mel(song, preset);
  if (r.kind == "mel" || r.kind == "db" || r.kind == "norm") {
    audio::Spectrogram out = mel;
    if (r.kind != "mel") out = audio::preset_db(mel, preset);
    if (r.kind == "norm") out = audio::normalize_clip(out);
    write_frames_by_bands(r.out, out);
    std::printf("%s: %lld frames x %lld bands (%s, %s) -> %s\n", r.song.c_str(),
                static_cast<long long>(out.cols()), static_cast<long long>(out.rows()),
                preset.name.c_str(), r.kind.c_str(), r.out.c_str());
    return;
  }
  const std::vector<float> onset = audio::preset_onset(audio::preset_db(mel, preset), preset);
  if (r.kind == "onset") {
    const std::int64_t shape[] = {static_cast<std::int64_t>(onset.size())};
    io::write_npy<float>(r.out, onset, shape);
    std::printf("%s: onset strength of %zu frames (%s) -> %s\n", r.song.c_str(), onset.size(),
                preset.name.c_str(), r.out.c_str());
    return;
  }
  const audio::BeatTrack beats = audio::preset_beats(onset, preset);
  const std::int64_t shape[] = {static_cast<std::int64_t>(beats.beat_frames.size())};
  io::write_npy<std::int64_t>(r.out, beats.beat_frames, shape);
  std::printf("%s: %zu beats at %.2f bpm (%s) -> %s\n", r.song.c_str(), beats.beat_frames.size(),
              beats.tempo_bpm, preset.name.c_str(), r.out.c_str());
}

int write_music_features(const MusicRequest& r) {
  std::vector<std::string> overrides = r.overrides;
  if (r.fps > 0) overrides.push_back("fps=" + std::to_string(r.fps));
  const audio::FeaturePreset preset = audio::load_feature_preset(r.preset, overrides);
  if (r.kind == "clip" && r.frames < 1)
    throw Error("--kind clip needs --frames F (the dance's frame count)");
  const audio::Audio song = audio::decode_audio(r.song, {.quiet = true});
  try {
    compute_and_write(song, preset, r);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(r.song, e.message());  // a problem with the song's contents (e.g. too short)
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write music features (mel, dB, onsets, beats, a dance's encoder input) as .npy"};
  MusicRequest music;
  CLI::Option* music_option =
      app.add_option("--music", music.song, "the song (WAV, FLAC, Ogg, MP3)");
  app.add_option("--preset", music.preset, "exact | official | a preset YAML file")
      ->capture_default_str();
  app.add_option("--set", music.overrides, "preset overrides, key=value (e.g. stft.hop=512)");
  app.add_option("--kind", music.kind, "what to write")
      ->check(CLI::IsMember({"mel", "db", "norm", "clip", "onset", "beats"}))
      ->capture_default_str();
  app.add_option("--fps", music.fps, "motion frame rate (exact: hop = sample_rate / fps)");
  app.add_option("--frames", music.frames, "the dance's frame count (for --kind clip)");
  app.add_option("--out", music.out, "the .npy file to write")->required();

  return dancepro::io::run_tool(app, argc, argv, [&] {
    if (*music_option) return write_music_features(music);
    throw dancepro::Error("nothing to compute: give --music SONG");
  });
}
