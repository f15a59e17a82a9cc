// features — the front end's outputs as .npy files, for researchers who work in numpy.
//
//   features --music SONG --preset exact|official|PRESET.yaml --kind KIND --out FILE.npy
//            [--fps 60] [--frames F] [--set key=value ...]
//   features --dance FILE.bvh --kind directions|motion|kinetic --out FILE.npy
//            [--skeleton PRESET|MAP.yaml]
//
// Music kinds (DESIGN §5.2, §9): mel (power), db, norm (db normalised over the song), clip (the
// music encoder's input for a dance of --frames F frames), written as float32 frames × bands;
// onset, float32 (frames,); beats, int64 frame indices.
// Dance kinds (DESIGN §4.3, §5.1, §6.4): directions, the 20 unit bone directions (T × 60);
// motion, the MotionEnc features (T × 126); kinetic, the AIST++ kinetic feature vector of the
// 21 canonical joints (63), all float32. Bad input prints one line `error: FILE: …`, exits 2 and
// writes nothing.
#include <CLI/CLI.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/eval/kinetic_features.hpp"
#include "dancepro/io/choices.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/motion_features.hpp"

namespace {

using namespace dancepro;

// The kinds of each input, listed once: --kind is parsed into them (and --help lists them) from
// these tables; below, only the enums are compared.
enum class MusicKind { Mel, Db, Norm, Clip, Onset, Beats };
enum class DanceKind { Directions, Motion, Kinetic };

constexpr std::array<io::Choice<MusicKind>, 6> kMusicKinds = {{{"mel", MusicKind::Mel},
                                                             {"db", MusicKind::Db},
                                                             {"norm", MusicKind::Norm},
                                                             {"clip", MusicKind::Clip},
                                                             {"onset", MusicKind::Onset},
                                                             {"beats", MusicKind::Beats}}};
constexpr std::array<io::Choice<DanceKind>, 3> kDanceKinds = {
    {{"directions", DanceKind::Directions}, {"motion", DanceKind::Motion}, {"kinetic", DanceKind::Kinetic}}};

// `text` as a kind of this input; otherwise the tool's one error line.
template <class Kind, std::size_t N>
Kind parse_kind(const std::array<io::Choice<Kind>, N>& kinds, const std::string& text) {
  if (const std::optional<Kind> kind = io::find_choice(kinds, text)) return *kind;
  throw Error("--kind " + text + ": not a kind of this input");
}

struct MusicRequest {
  std::string song;
  std::string preset = "exact";
  std::vector<std::string> overrides;
  MusicKind kind = MusicKind::Mel;
  std::optional<double> fps;            // none: the preset's
  std::optional<std::int64_t> frames;   // for kind "clip"
  std::string out;
};

// Features go out as float32: a value that overflowed upstream, or that only a double holds
// (a BVH value of 1e308), is refused with the input named rather than written as inf or NaN.
void require_finite(std::span<const float> values, const std::string& input, const std::string& kind) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error(input, kind + " value " + std::to_string(i) + " is " + std::to_string(values[i]) +
                             ": the input's numbers are too large for float32 features");
}

const char* kind_name(const MusicRequest& r) { return io::choice_name(kMusicKinds, r.kind); }

void write_frames_by_bands(const MusicRequest& r, const audio::Spectrogram& s) {
  require_finite(std::span<const float>(s.data(), static_cast<std::size_t>(s.size())), r.song, kind_name(r));
  // Column-major bands × frames is C-order frames × bands.
  const std::int64_t shape[] = {s.cols(), s.rows()};
  io::write_npy(r.out, io::DType::Float32, shape, s.data());
}

// Computes the requested kind from the decoded song and writes it.
void compute_and_write(const audio::Audio& song, const audio::FeaturePreset& preset,
                       const MusicRequest& r) {
  if (r.kind == MusicKind::Clip) {
    const audio::Spectrogram clip = audio::music_features_for_dance(song, preset, *r.frames);
    write_frames_by_bands(r, clip);
    std::printf("%s: %lld frames x %lld bands (%s, clip) -> %s\n", r.song.c_str(),
                static_cast<long long>(clip.cols()), static_cast<long long>(clip.rows()),
                preset.name.c_str(), r.out.c_str());
    return;
  }
  const audio::Spectrogram mel = audio::preset_mel(song, preset);
  if (r.kind == MusicKind::Mel || r.kind == MusicKind::Db || r.kind == MusicKind::Norm) {
    audio::Spectrogram out = mel;
    if (r.kind != MusicKind::Mel) out = audio::preset_db(mel, preset);
    if (r.kind == MusicKind::Norm) out = audio::normalize_clip(out);
    write_frames_by_bands(r, out);
    std::printf("%s: %lld frames x %lld bands (%s, %s) -> %s\n", r.song.c_str(),
                static_cast<long long>(out.cols()), static_cast<long long>(out.rows()),
                preset.name.c_str(), kind_name(r), r.out.c_str());
    return;
  }
  const std::vector<float> onset = audio::preset_onset(audio::preset_db(mel, preset), preset);
  if (r.kind == MusicKind::Onset) {
    require_finite(onset, r.song, kind_name(r));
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

// The shortest text that reads back to `value` (std::to_string would print 1e-7 as 0.000000).
std::string exact_text(double value) {
  char text[32];
  return {text, std::to_chars(text, text + sizeof text, value).ptr};
}

int write_music_features(const MusicRequest& r) {
  std::vector<std::string> overrides = r.overrides;
  if (r.fps) {
    // Checked here, not left to the default: --fps 0 once meant "the preset's".
    if (!std::isfinite(*r.fps) || *r.fps <= 0)
      throw Error("--fps " + exact_text(*r.fps) + ": must be a positive number of frames per second");
    overrides.push_back("fps=" + exact_text(*r.fps));
  }
  const audio::FeaturePreset preset = audio::load_feature_preset(r.preset, overrides);
  if (r.kind == MusicKind::Clip) {
    if (!r.frames) throw Error("--kind clip needs --frames F (the dance's frame count)");
    // The clip holds F frames of every band, sized from this number before anything is read: a
    // dance longer than the BVH reader takes cannot exist, so that is the limit.
    if (*r.frames < 1 || *r.frames > motion::kMaxBvhFrames)
      throw Error("--frames " + std::to_string(*r.frames) + ": a dance has 1 to " +
                  std::to_string(motion::kMaxBvhFrames) + " frames (the BVH reader's limit)");
  }
  const audio::Audio song = audio::decode_audio(r.song, {.quiet = true});
  try {
    compute_and_write(song, preset, r);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(r.song, e.message());  // a problem with the song's contents (e.g. too short)
  }
  return 0;
}

struct DanceRequest {
  std::string bvh;
  DanceKind kind = DanceKind::Directions;
  std::string skeleton = "auto";  // a preset, a map file, or auto-detection among the presets
  std::string out;
};

motion::JointMap joint_map_for(const motion::Skeleton& skeleton, const DanceRequest& r) {
  if (r.skeleton != "auto") return motion::load_joint_map(r.skeleton);
  if (auto map = motion::detect_joint_map(skeleton)) return *map;
  throw Error(r.bvh, "no skeleton preset matches this hierarchy: give --skeleton MAP.yaml");
}

const char* kind_name(const DanceRequest& r) { return io::choice_name(kDanceKinds, r.kind); }

void write_frames_by_channels(const DanceRequest& r, std::span<const double> values,
                              std::int64_t channels) {
  const std::vector<float> narrowed(values.begin(), values.end());
  require_finite(narrowed, r.bvh, kind_name(r));
  const std::int64_t shape[] = {static_cast<std::int64_t>(values.size()) / channels, channels};
  io::write_npy<float>(r.out, narrowed, shape);
}

void compute_and_write(const DanceRequest& r) {
  const motion::Motion dance = motion::motion_from_bvh(motion::read_bvh(r.bvh));
  const motion::CanonicalJoints canonical =
      motion::resolve_canonical_joints(joint_map_for(dance.skeleton, r), dance.skeleton, r.bvh);
  const std::vector<Eigen::Vector3d> positions = motion::select_canonical(
      motion::global_positions(dance), dance.joint_count(), canonical);
  const auto frames = static_cast<long long>(dance.frames);
  if (r.kind == DanceKind::Directions) {
    const auto lengths = motion::canonical_bone_lengths(dance.skeleton, canonical);
    const auto directions = motion::bone_directions(positions, lengths);
    const std::span<const double> flat(directions.front().data(), 3 * directions.size());
    write_frames_by_channels(r, flat, motion::kBoneDirectionChannels);
  } else if (r.kind == DanceKind::Motion) {
    write_frames_by_channels(r, motion::motion_features(positions), motion::kMotionFeatureChannels);
  } else {
    std::vector<int> joints(motion::kCanonicalJointCount);
    for (int j = 0; j < motion::kCanonicalJointCount; ++j) joints[j] = j;
    eval::KineticFeatureOptions options;
    options.frame_time = 1.0 / dance.fps;
    const Eigen::VectorXd features =
        eval::kinetic_features(positions, motion::kCanonicalJointCount, joints, options);
    const std::vector<float> narrowed(features.data(), features.data() + features.size());
    require_finite(narrowed, r.bvh, kind_name(r));
    const std::int64_t shape[] = {features.size()};
    io::write_npy<float>(r.out, narrowed, shape);
  }
  std::printf("%s: %s of %lld frames -> %s\n", r.bvh.c_str(), kind_name(r), frames,
              r.out.c_str());
}

int write_dance_features(const DanceRequest& r) {
  try {
    compute_and_write(r);
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(r.bvh, e.message());  // a problem with the dance's contents (e.g. too short)
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write music features (mel, dB, onsets, beats, a dance's encoder input) or dance "
               "features (bone directions, MotionEnc features, kinetic features) as .npy"};
  MusicRequest music;
  DanceRequest dance;
  std::string kind;
  std::string out;
  CLI::Option* music_option =
      app.add_option("--music", music.song, "the song (WAV, FLAC, Ogg, MP3)");
  CLI::Option* dance_option = app.add_option("--dance", dance.bvh, "the dance (BVH)");
  music_option->excludes(dance_option);
  app.add_option("--skeleton", dance.skeleton,
                 "--dance: joint map preset (" + motion::joint_map_preset_list() + "), MAP.yaml, or auto")
      ->capture_default_str();
  app.add_option("--preset", music.preset, "exact | official | a preset YAML file")
      ->capture_default_str();
  app.add_option("--set", music.overrides, "preset overrides, key=value (e.g. stft.hop=512)");
  app.add_option("--kind", kind,
                 "--music: " + io::join_choices(kMusicKinds, "|", "|") + " (default " + io::choice_name(kMusicKinds, music.kind) +
                     "); --dance: " + io::join_choices(kDanceKinds, "|", "|") + " (default " + io::choice_name(kDanceKinds, dance.kind) + ")");
  app.add_option("--fps", music.fps, "motion frame rate (exact: hop = sample_rate / fps)");
  app.add_option("--frames", music.frames, "the dance's frame count (for --kind clip)");
  app.add_option("--out", out, "the .npy file to write")->required();

  return dancepro::io::run_tool(app, argc, argv, [&] {
    if (*music_option) {
      if (!kind.empty()) music.kind = parse_kind(kMusicKinds, kind);
      music.out = out;
      return write_music_features(music);
    }
    if (*dance_option) {
      if (!kind.empty()) dance.kind = parse_kind(kDanceKinds, kind);
      dance.out = out;
      return write_dance_features(dance);
    }
    throw dancepro::Error("nothing to compute: give --music SONG or --dance FILE.bvh");
  });
}
