// `enhance` end to end (DESIGN §2 "pipeline", §5.6 "Inference", §9): a dancer's BVH and a song in,
// the dance aligned to the song and its amplitude restored, written on the dancer's own skeleton.
//
// The steps, for a dance of T frames at its own rate and a song:
//  1. the skeleton's canonical rig (canonical_rig.hpp: roles, End Site tips, synthesised joints,
//     up axis, units) and the dance as a rig motion, y-up, resampled to the networks' 60 fps;
//  2. the song's clip from `music_offset_s` for the dance's duration, its music features with
//     the models' preset, and its beats (exact preset);
//  3. the network inputs as training made them (data/network_inputs.hpp), the alignment network's
//     affinity and its DTW path (train/dance_inference.hpp): which input frame performs each
//     music frame;
//  4. the enhancement network's bone directions in music time (DanceEnc warped by the path);
//  5. the input retimed along the path at its own rate (every joint, fingers and props too: the
//     root track and the rotations slerped at the fractional input frame each output frame
//     shows), then the canonical joints' rotations solved from the network's directions on that
//     retimed input (rotations_from_directions.hpp: the file's own hierarchy, offsets and twists);
//  6. optionally foot-skate cleanup; back to the file's frame and joints; the input's channels,
//     Euler orders and frame time.
// Modes: Full (all of it), Align (steps 1–3 and 5 without the network's directions: the input's
// poses retimed to the song, the paper's Fig. 12), Spatial (the identity path: amplitude only).
//
// Lengths: the output has the input's frame count and rate. The song must cover the dance from
// the offset (to within one frame), else dancepro::Error.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <c10/core/Device.h>
#include <torch/types.h>

#include "dancepro/align/path.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/canonical_rig.hpp"
#include "dancepro/pipeline/beat_timing.hpp"
#include "dancepro/pipeline/models.hpp"

namespace dancepro::pipeline {

enum class EnhanceMode { Full, Align, Spatial };
// "full", "align", "spatial".
const char* mode_name(EnhanceMode mode);
// Whether a run of `mode` with `models` computes the alignment network's affinity and path: not
// --mode spatial, nor an enhancement network trained without alignment (model.alignment none).
bool computes_alignment(const Models& models, EnhanceMode mode);

// "full", "align" or "spatial"; throws dancepro::Error (naming --mode) for anything else.
EnhanceMode parse_mode(const std::string& name);
// The modes' spellings joined: "full | align | spatial" from (" | ", " | ").
std::string mode_names(std::string_view separator, std::string_view last_separator);
// Whether a mode needs the alignment network and the enhancement network.
bool needs_alignment(EnhanceMode mode);
bool needs_enhancement(EnhanceMode mode);

inline constexpr double kNetworkFps = 60;  // the rate the networks were trained at

struct EnhanceOptions {
  EnhanceMode mode = EnhanceMode::Full;
  double music_offset_s = 0;   // where in the song the dance starts, seconds ≥ 0
  // How far (seconds) the path may stray from the dance's own timing: a Sakoe–Chiba band of
  // DTW; 0 leaves it free, as the authors' DTW does.
  double band_s = 0;
  motion::RigOptions rig;      // skeleton map, up axis, units
  bool foot_lock = false;      // foot-skate cleanup of the output (motion/foot_lock.hpp)
  bool keep_affinity = false;  // keep the normalised affinity in the result (for a plot)
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct EnhanceResult {
  motion::BvhFile bvh;           // the output: the input's hierarchy, channels and frame time
  motion::CanonicalRig rig;
  int network_frames = 0;        // the dance at 60 fps
  // 60-fps frames: rows input, columns music (identity in Spatial mode and for a model trained
  // without alignment; one cell per column, not a DTW path, for a model trained without DTW).
  align::Path path;
  std::vector<double> matched;   // m̂ per 60-fps music frame: the fractional 60-fps input frame performed
  // Per output frame (input rate), the fractional input frame it shows: `--alignment-out`.
  std::vector<double> alignment;
  torch::Tensor affinity;        // the normalised L × L affinity when options.keep_affinity (not Spatial)
  double dance_seconds = 0;
  double song_seconds = 0;       // the whole song
  std::vector<int> music_beats;  // beat frames at 60 fps from the dance's start
  double tempo_bpm = 0;
  std::vector<BeatTiming> beats; // per music beat: the dance's timing before and after
  std::vector<StageTime> stages; // seconds per step, in order
};

class Enhancer {
 public:
  // `models` must hold the networks the modes in use need (load_models). `bf16` autocasts the
  // networks on CUDA.
  Enhancer(Models models, const c10::Device& device, bool bf16 = false);

  const Models& models() const { return models_; }
  const c10::Device& device() const { return device_; }

  // One dance. `dance_source` and `song_source` name the inputs in errors. Throws dancepro::Error
  // for a skeleton the rig cannot map, a dance of fewer than 2 frames at 60 fps, a song shorter
  // than the dance from the offset or silent there, a mode whose network is not loaded.
  // Thread-safe: several dances may run at once on one Enhancer.
  EnhanceResult enhance(const motion::BvhFile& dance, const std::string& dance_source, const audio::Audio& song,
                        const std::string& song_source, const EnhanceOptions& options) const;

  // The same from files, with their reading and decoding timed as the first stages. `decoding`:
  // as for audio::decode_audio (quiet only where one thread decodes: it silences the process's
  // stderr while it runs).
  EnhanceResult enhance_files(const std::filesystem::path& dance, const std::filesystem::path& song,
                              const EnhanceOptions& options, const audio::DecodeOptions& decoding = {}) const;

 private:
  Models models_;
  c10::Device device_;
  bool bf16_;
};

// The default output of `dance`: "<stem>.enhanced.bvh" beside it (never the input itself).
std::filesystem::path default_output_path(const std::filesystem::path& dance);

}  // namespace dancepro::pipeline
