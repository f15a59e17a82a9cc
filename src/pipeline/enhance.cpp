#include "dancepro/pipeline/enhance.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "dancepro/align/best_match.hpp"
#include "dancepro/align/path.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/data/alignment.hpp"
#include "dancepro/data/song_features.hpp"
#include "dancepro/data/network_inputs.hpp"
#include "dancepro/eval/beat_align.hpp"
#include "dancepro/io/choices.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/foot_lock.hpp"
#include "dancepro/motion/resample.hpp"
#include "dancepro/motion/rotations_from_directions.hpp"
#include "dancepro/train/dance_inference.hpp"

namespace dancepro::pipeline {
namespace {

constexpr std::array<io::Choice<EnhanceMode>, 3> kModes{{
    {"full", EnhanceMode::Full}, {"align", EnhanceMode::Align}, {"spatial", EnhanceMode::Spatial}}};

class Stopwatch {
 public:
  explicit Stopwatch(std::vector<StageTime>& stages) : stages_(stages) {}
  // Records the time since the last lap (or the start) as `stage`.
  void lap(std::string stage) {
    const auto now = std::chrono::steady_clock::now();
    stages_.push_back({std::move(stage), std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }

 private:
  std::vector<StageTime>& stages_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Errors of the motion module say what is wrong but not in which file.
template <class F>
auto naming(const std::string& source, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    throw Error(source, e.message());
  }
}

// Linear interpolation of `values` at fractional index `s`, clamped to its ends.
double value_at(std::span<const double> values, double s) {
  const double last = static_cast<double>(values.size() - 1);
  s = std::clamp(s, 0.0, last);
  const auto a = static_cast<std::size_t>(std::floor(s));
  const std::size_t b = std::min(a + 1, values.size() - 1);
  const double w = s - static_cast<double>(a);
  return w == 0 ? values[a] : (1 - w) * values[a] + w * values[b];
}

// The music side of a dance: its network input and the song's beats in the dance's frames.
struct MusicClip {
  std::vector<float> features;   // frames × 80
  std::vector<int> beats;        // 60-fps frames from the dance's start
  double tempo_bpm = 0;
};

// The song from `offset_s` for `frames` frames at 60 fps. The features are cut from the whole
// song's dB (data::dance_music_features, as the training cache does), starting at the music frame
// nearest the offset, so every column sees the real signal around it; the beats are the whole
// song's (exact preset, as eval's Beat Align Score takes them), shifted the same way.
MusicClip music_clip(const audio::Audio& song, const std::string& source, const audio::FeaturePreset& preset,
                     double offset_s, double dance_seconds, double frame_time, int frames) {
  if (!(offset_s >= 0) || !std::isfinite(offset_s))
    throw Error("--music-offset: expected a number of seconds ≥ 0, got " + std::to_string(offset_s));
  const double song_seconds = song.duration_seconds();
  if (song_seconds + frame_time + 1e-9 < offset_s + dance_seconds) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "the song lasts %.3f s; from --music-offset %.3f s it is shorter than the dance (%.3f s): "
                  "give a longer song or an earlier offset",
                  song_seconds, offset_s, dance_seconds);
    throw Error(source, text);
  }
  const auto first = static_cast<std::size_t>(std::llround(offset_s * song.sample_rate));
  const auto last = std::min(song.samples.size(), static_cast<std::size_t>(std::llround((offset_s + dance_seconds) * song.sample_rate)));
  float loudest = 0;
  for (std::size_t i = first; i < last; ++i) loudest = std::max(loudest, std::abs(song.samples[i]));
  // −80 dBFS: below the 80 dB range of the features, so the clip would be all floor.
  if (loudest < 1e-4f) {
    char text[200];
    std::snprintf(text, sizeof text, "the song is silent from %.3f s to %.3f s (no sample above -80 dBFS): alignment needs music",
                  offset_s, offset_s + dance_seconds);
    throw Error(source, text);
  }
  MusicClip clip;
  const audio::Audio at_rate = audio::to_preset_rate(song, preset);
  const audio::Spectrogram db = audio::preset_db(audio::preset_mel(at_rate, preset), preset);
  const auto column = [&](const audio::FeaturePreset& p) {
    return std::llround(offset_s * p.sample_rate / audio::preset_hop(p));
  };
  const Eigen::Index start = std::min<Eigen::Index>(column(preset), db.cols());
  data::SongFeatures from_offset{"clip", static_cast<int>(db.cols() - start), {}};
  from_offset.values.assign(db.data() + start * db.rows(), db.data() + db.size());
  clip.features = data::dance_music_features(from_offset, frames, preset);

  const audio::FeaturePreset exact = audio::exact_preset();
  const audio::Spectrogram exact_db =
      preset.name == exact.name ? db : audio::preset_db(audio::preset_mel(audio::to_preset_rate(song, exact), exact), exact);
  const audio::BeatTrack beats = audio::preset_beats(audio::preset_onset(exact_db, exact), exact);
  const std::int64_t shift = column(exact);
  for (const std::int64_t b : beats.beat_frames)
    if (b >= shift && b - shift < frames) clip.beats.push_back(static_cast<int>(b - shift));
  clip.tempo_bpm = beats.tempo_bpm;
  return clip;
}

// Unit bone directions (frames × 20) of a network output (frames × 60), normalised.
std::vector<Eigen::Vector3d> unit_directions(std::span<const float> raw) {
  std::vector<Eigen::Vector3d> out(raw.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = Eigen::Vector3f(&raw[3 * i]).cast<double>();
    const double norm = out[i].norm();
    if (norm > 0) out[i] /= norm;
  }
  return out;
}

// Directions at 60-fps positions i / step, i < count: per bone, the two neighbours blended and
// renormalised (whole positions copy their frame).
std::vector<Eigen::Vector3d> directions_at_rate(const std::vector<Eigen::Vector3d>& directions, int frames,
                                                double step, int count) {
  constexpr int bones = motion::kCanonicalBoneCount;
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(count) * bones);
  for (int i = 0; i < count; ++i) {
    const double s = std::clamp(i / step, 0.0, frames - 1.0);
    const int a = std::min(static_cast<int>(std::floor(s + 1e-9)), frames - 1);
    const int b = std::min(a + 1, frames - 1);
    const double w = std::max(0.0, s - a);
    for (int c = 0; c < bones; ++c) {
      const Eigen::Vector3d& da = directions[static_cast<std::size_t>(a) * bones + c];
      const Eigen::Vector3d& db = directions[static_cast<std::size_t>(b) * bones + c];
      Eigen::Vector3d d = w < 1e-9 ? da : Eigen::Vector3d((1 - w) * da + w * db);
      if (d.norm() > 0) d.normalize();
      out[static_cast<std::size_t>(i) * bones + c] = d;
    }
  }
  return out;
}

// Kinematic beats (eval::motion_beats, Bailando's) of a rig motion's canonical joints at 60 fps.
std::vector<int> kinematic_beats(const motion::Motion& motion_60, const motion::CanonicalJoints& canonical) {
  return eval::motion_beats(motion::global_positions(motion_60), motion_60.joint_count(), canonical);
}

// The band in 60-fps frames; a band narrower than one frame would allow only the diagonal.
int band_frames(double band_s) {
  if (!(band_s >= 0) || !std::isfinite(band_s)) throw Error("--band: expected seconds ≥ 0, got " + std::to_string(band_s));
  return band_s == 0 ? 0 : std::max(1, static_cast<int>(std::lround(band_s * kNetworkFps)));
}

// How a run warps the dance: --mode align always by the DTW path, --mode spatial never, --mode
// full as the enhancement network was trained (its model.alignment).
nn::EnhanceAlignment warp_of(const Models& models, EnhanceMode mode) {
  if (mode == EnhanceMode::Spatial) return nn::EnhanceAlignment::None;
  if (mode == EnhanceMode::Align || !models.enhance) return nn::EnhanceAlignment::Dtw;
  return nn::enhance_alignment(models.enhance->config);
}

}  // namespace

const char* mode_name(EnhanceMode mode) { return io::choice_name(kModes, mode); }

bool computes_alignment(const Models& models, EnhanceMode mode) {
  return warp_of(models, mode) != nn::EnhanceAlignment::None;
}

EnhanceMode parse_mode(const std::string& name) { return io::parse_choice(kModes, name, "--mode"); }

std::string mode_names(std::string_view separator, std::string_view last_separator) {
  return io::join_choices(kModes, separator, last_separator);
}

bool needs_alignment(EnhanceMode mode) { return mode != EnhanceMode::Spatial; }
bool needs_enhancement(EnhanceMode mode) { return mode != EnhanceMode::Align; }

Enhancer::Enhancer(Models models, const c10::Device& device, bool bf16)
    : models_(std::move(models)), device_(device), bf16_(bf16) {}

EnhanceResult Enhancer::enhance(const motion::BvhFile& dance, const std::string& dance_source, const audio::Audio& song,
                                const std::string& song_source, const EnhanceOptions& options) const {
  if (needs_alignment(options.mode) && !models_.align)
    throw Error(std::string("--mode ") + mode_name(options.mode) + " needs the alignment network, which is not loaded");
  if (needs_enhancement(options.mode) && !models_.enhance)
    throw Error(std::string("--mode ") + mode_name(options.mode) + " needs the enhancement network, which is not loaded");
  EnhanceResult result;
  Stopwatch clock(result.stages);

  // 1. The rig and the dance at 60 fps.
  const motion::Motion file_motion = naming(dance_source, [&] { return motion::motion_from_bvh(dance); });
  result.rig = motion::make_rig(file_motion.skeleton, options.rig, dance_source);
  motion::frame_rig(result.rig, file_motion, options.rig, dance_source);
  const motion::CanonicalRig& rig = result.rig;
  const motion::Motion rig_motion = motion::to_rig_motion(rig, file_motion);
  const double step = motion::resample_step(rig_motion.fps, kNetworkFps);
  const motion::Motion net_motion = naming(dance_source, [&] { return motion::resample(rig_motion, kNetworkFps); });
  const int frames = net_motion.frames;
  if (frames < 2)
    throw Error(dance_source, "the dance has " + std::to_string(frames) + " frame at 60 fps; it needs at least 2");
  result.network_frames = frames;
  result.dance_seconds = dance.duration();
  const data::DanceArrays arrays = data::dance_arrays(net_motion, rig.canonical);
  const std::vector<float> motion_input = data::motion_features(arrays.directions, arrays.root_positions, arrays.bone_lengths);
  clock.lap("skeleton and motion features");

  // 2. The music.
  result.song_seconds = song.duration_seconds();
  const audio::FeaturePreset preset = audio::load_feature_preset(models_.music_preset);
  const MusicClip clip =
      music_clip(song, song_source, preset, options.music_offset_s, result.dance_seconds, dance.frame_time, frames);
  result.music_beats = clip.beats;
  result.tempo_bpm = clip.tempo_bpm;
  clock.lap("music features and beats");

  // 3. The alignment, as the enhancement network was trained to be warped (`model.alignment`:
  //    the paper's Table 2 variants keep their own at inference): the DTW path of the alignment
  //    network's affinity; per music frame its best match (W/O DTW: no path, the matches may go
  //    back and forth); or none (W/O Alignment, and --mode spatial: the dance keeps its timing).
  const nn::EnhanceAlignment warp = warp_of(models_, options.mode);
  data::SparseAlignment network_warp;
  if (warp == nn::EnhanceAlignment::None) {
    for (int i = 0; i < frames; ++i) result.path.push_back({i, i});
  } else {
    nn::AlignNet net = models_.align->net;
    const train::PathOptions path_options{.dtw = train::parse_dtw_place("auto", device_),
                                          .band_frames = band_frames(options.band_s),
                                          .keep_affinity = options.keep_affinity};
    if (warp == nn::EnhanceAlignment::Dtw) {
      train::AlignmentPrediction prediction =
          train::predict_alignment(net, motion_input, clip.features, frames, device_, bf16_, path_options);
      result.path = std::move(prediction.path);
      result.affinity = prediction.affinity;
    } else {
      const torch::Tensor affinity =
          train::predict_affinity(net, motion_input, clip.features, frames, device_, bf16_).cpu().contiguous();
      const Eigen::Map<const align::CostMatrix<float>> cost(affinity.data_ptr<float>(), frames, frames);
      const std::vector<std::int64_t> matches = align::best_row_per_column(cost);
      for (int j = 0; j < frames; ++j) result.path.push_back({static_cast<int>(matches[j]), j});
      result.matched.assign(matches.begin(), matches.end());
      network_warp = data::best_match_alignment(matches, frames);
      if (options.keep_affinity) result.affinity = affinity;
    }
  }
  if (warp != nn::EnhanceAlignment::BestMatch) result.matched = align::mean_row_per_column(result.path, frames, frames);
  clock.lap("alignment (networks and DTW)");

  // 4. The enhancement network, in music time.
  std::vector<Eigen::Vector3d> directions;
  if (needs_enhancement(options.mode)) {
    nn::EnhanceNet net = models_.enhance->net;
    if (warp != nn::EnhanceAlignment::BestMatch) network_warp = data::path_alignment(result.path, frames);
    directions = unit_directions(train::enhance_directions(net, arrays.directions, frames, network_warp,
                                                           /*identity_padding=*/true, device_, bf16_));
  }
  clock.lap("enhancement network");

  // 5. The input retimed at its own rate, and the network's directions on it.
  const int out_frames = static_cast<int>(dance.frame_count);
  result.alignment.resize(static_cast<std::size_t>(out_frames));
  for (int i = 0; i < out_frames; ++i) result.alignment[i] = step * value_at(result.matched, i / step);
  motion::Motion output = motion::retime(rig_motion, result.alignment);
  if (!directions.empty()) {
    output = motion::rotations_from_directions(output, rig.canonical,
                                               directions_at_rate(directions, frames, step, out_frames), rig.pass_through);
  }
  if (options.foot_lock) output = motion::lock_feet(output, rig.canonical, rig.scale, rig.pass_through);
  clock.lap("rotations on the dancer's skeleton");

  // 6. Back to the file's joints and frame; the timing on the beats before and after.
  result.bvh = motion::bvh_from_motion(motion::from_rig_motion(rig, output), dance);
  result.bvh.frame_time = dance.frame_time;
  result.beats = beat_timing(clip.beats, result.matched, kinematic_beats(net_motion, rig.canonical),
                             kinematic_beats(motion::resample(output, kNetworkFps), rig.canonical), kNetworkFps);
  clock.lap("output");
  return result;
}

EnhanceResult Enhancer::enhance_files(const std::filesystem::path& dance, const std::filesystem::path& song,
                                      const EnhanceOptions& options, const audio::DecodeOptions& decoding) const {
  std::vector<StageTime> reading;
  Stopwatch clock(reading);
  const motion::BvhFile bvh = motion::read_bvh(dance);
  clock.lap("read the dance");
  const audio::Audio audio = audio::decode_audio(song, decoding);
  clock.lap("decode the song");
  EnhanceResult result = enhance(bvh, dance.string(), audio, song.string(), options);
  result.stages.insert(result.stages.begin(), reading.begin(), reading.end());
  return result;
}

std::filesystem::path default_output_path(const std::filesystem::path& dance) {
  std::filesystem::path out = dance;
  out.replace_extension(".enhanced.bvh");
  return out;
}

}  // namespace dancepro::pipeline
