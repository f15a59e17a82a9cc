#include "dancepro/audio/feature_preset.hpp"

#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {

FeaturePreset exact_preset() { return FeaturePreset{}; }

FeaturePreset official_preset() {
  // DESIGN §5.2: the authors' music_match under librosa 0.8.1 defaults.
  FeaturePreset p;
  p.name = "official";
  p.stft = {.n_fft = 1024, .hop = 736, .padding = "reflect"};
  p.db = {.scale = "amplitude", .ref = 1, .amin = 1e-5, .top_db = 80};
  p.clip.rule = "authors";
  return p;
}

io::ConfigSchema feature_preset_schema(FeaturePreset& p) {
  return {
      {"name", &p.name, "preset name, recorded with the features"},
      {"sample_rate", &p.sample_rate, "Hz; songs at other rates are resampled to it (libsoxr)"},
      {"fps", &p.fps, "motion frames per second of the dances"},
      {"stft.n_fft", &p.stft.n_fft, "FFT and window length in samples (periodic Hann)"},
      {"stft.hop", &p.stft.hop, "samples between frames; 0 = sample_rate / fps"},
      {"stft.padding", &p.stft.padding, "centred frames padded with", {"zero", "reflect"}},
      {"mel.n_mels", &p.mel.n_mels, "mel bands"},
      {"mel.fmin", &p.mel.fmin, "lowest band edge in Hz"},
      {"mel.fmax", &p.mel.fmax, "highest band edge in Hz; 0 = sample_rate / 2"},
      {"mel.scale", &p.mel.scale, "mel scale", {"slaney", "htk"}},
      {"mel.norm", &p.mel.norm, "band normalisation", {"slaney", "none"}},
      {"db.scale", &p.db.scale,
       "power: power_to_db; amplitude: amplitude_to_db of the power mel (the authors')",
       {"power", "amplitude"}},
      {"db.ref", &p.db.ref, "reference value (0 dB)"},
      {"db.amin", &p.db.amin, "smallest value before the log"},
      {"db.top_db", &p.db.top_db, "floor this many dB below the maximum; < 0 = none"},
      {"clip.rule", &p.clip.rule,
       "features of a dance of F frames: frames = STFT frames 0..F-1; authors = cut and repeat tail",
       {"frames", "authors"}},
      {"clip.normalize", &p.clip.normalize, "(x - mean) / (max - min) over the clip"},
      {"onset.lag", &p.onset.lag, "frames between compared spectra"},
      {"onset.n_fft", &p.onset.n_fft, "n_fft of onset_strength's centring shift (librosa: 2048)"},
      {"onset.aggregate", &p.onset.aggregate, "across bands", {"mean", "median"}},
      {"beats.start_bpm", &p.beats.start_bpm, "centre of the tempo prior"},
      {"beats.tightness", &p.beats.tightness, "how strictly beats keep the tempo"},
      {"beats.trim", &p.beats.trim, "drop weak leading and trailing beats"},
  };
}

FeaturePreset load_feature_preset(const std::string& name_or_file,
                                  std::span<const std::string> overrides) {
  FeaturePreset preset;
  std::filesystem::path file;
  if (name_or_file == "official") preset = official_preset();
  else if (name_or_file != "exact") file = name_or_file;
  load_config(feature_preset_schema(preset), file, overrides);
  validate_preset(preset);
  return preset;
}

namespace {

[[noreturn]] void invalid(const FeaturePreset& p, const std::string& field, const std::string& why) {
  throw Error("preset '" + p.name + "': " + field + " " + why);
}

}  // namespace

void validate_preset(const FeaturePreset& p) {
  if (!(p.sample_rate > 0) || !std::isfinite(p.sample_rate)) invalid(p, "sample_rate", "must be positive");
  if (!(p.fps > 0) || !std::isfinite(p.fps)) invalid(p, "fps", "must be positive");
  if (p.stft.n_fft < 2) invalid(p, "stft.n_fft", "must be at least 2");
  if (p.stft.hop < 0) invalid(p, "stft.hop", "must be positive (0: sample_rate / fps)");
  if (p.stft.hop == 0) {
    const double hop = p.sample_rate / p.fps;
    if (hop < 1 || hop != std::floor(hop))
      invalid(p, "stft.hop", "is 0 (sample_rate / fps) but " + std::to_string(p.sample_rate) +
                                 " / " + std::to_string(p.fps) + " is not a whole number of samples");
  }
  if (p.mel.n_mels < 1) invalid(p, "mel.n_mels", "must be at least 1");
  const double fmax = p.mel.fmax > 0 ? p.mel.fmax : p.sample_rate / 2;
  if (p.mel.fmin < 0 || p.mel.fmin >= fmax) invalid(p, "mel.fmin", "must be in [0, fmax)");
  if (fmax > p.sample_rate / 2) invalid(p, "mel.fmax", "must not exceed sample_rate / 2");
  if (!(p.db.amin > 0)) invalid(p, "db.amin", "must be positive");
  if (!(p.db.ref > 0)) invalid(p, "db.ref", "must be positive");
  if (p.onset.lag < 1) invalid(p, "onset.lag", "must be at least 1");
  if (p.onset.n_fft < 1) invalid(p, "onset.n_fft", "must be at least 1");
  if (!(p.beats.start_bpm > 0)) invalid(p, "beats.start_bpm", "must be positive");
  if (!(p.beats.tightness > 0)) invalid(p, "beats.tightness", "must be positive");
}

int preset_hop(const FeaturePreset& p) {
  return p.stft.hop > 0 ? p.stft.hop : static_cast<int>(p.sample_rate / p.fps);
}

StftOptions stft_options(const FeaturePreset& p) {
  return {.n_fft = p.stft.n_fft,
          .hop = preset_hop(p),
          .win_length = 0,
          .center = true,
          .padding = p.stft.padding == "reflect" ? Padding::Reflect : Padding::Zero};
}

MelOptions mel_options(const FeaturePreset& p) {
  return {.n_mels = p.mel.n_mels,
          .fmin = p.mel.fmin,
          .fmax = p.mel.fmax,
          .scale = p.mel.scale == "htk" ? MelScale::Htk : MelScale::Slaney,
          .norm = p.mel.norm == "none" ? MelNorm::None : MelNorm::Slaney};
}

OnsetOptions onset_options(const FeaturePreset& p) {
  return {.hop = preset_hop(p),
          .lag = p.onset.lag,
          .max_size = 1,
          .center = true,
          .n_fft = p.onset.n_fft,
          .aggregate = p.onset.aggregate == "median" ? OnsetAggregate::Median : OnsetAggregate::Mean};
}

BeatOptions beat_options(const FeaturePreset& p) {
  BeatOptions o;
  o.tightness = p.beats.tightness;
  o.trim = p.beats.trim;
  o.tempo.start_bpm = p.beats.start_bpm;
  return o;
}

}  // namespace dancepro::audio
