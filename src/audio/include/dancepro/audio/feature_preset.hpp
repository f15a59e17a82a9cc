// The two ways dancepro turns a song into music features (DESIGN §9, "The two audio presets"):
// a FeaturePreset is just the option set of the chain decode → resample → mel → dB → (onsets,
// beats), plus the rule that makes the features of a dance of F frames. The shipped presets are
// configs/audio/exact.yaml and configs/audio/official.yaml; exact_preset() and official_preset()
// are the same values (a test keeps them equal).
//
//   exact (default): hop = sample_rate/fps (735 at 44.1 kHz, 60 fps), so music frame t is motion
//     frame t; n_fft 2048, zero padding (librosa ≥ 0.9); power_to_db(ref 1, amin 1e-10, top 80).
//   official (the authors'): hop 736 (59.92 frames/s), n_fft 1024, reflect padding (librosa
//     0.8.1); amplitude_to_db of the *power* mel; the authors' cut-and-repeat-tail clip rule.
// Both: 44.1 kHz, 80 Slaney mel bands over 0–sr/2 with Slaney area norm, clip normalisation.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "dancepro/audio/beat_track.hpp"
#include "dancepro/audio/mel_filterbank.hpp"
#include "dancepro/audio/onset.hpp"
#include "dancepro/audio/stft.hpp"
#include "dancepro/io/config.hpp"

namespace dancepro::audio {

struct FeaturePreset {
  std::string name = "exact";
  double sample_rate = 44100;  // Hz; songs at other rates are resampled to it
  double fps = 60;             // motion frames per second of the dances the features are for

  struct Stft {
    int n_fft = 2048;
    int hop = 0;                   // samples; 0 means sample_rate/fps, which must be whole
    std::string padding = "zero";  // zero|reflect
  } stft;

  struct Mel {
    int n_mels = 80;
    double fmin = 0;
    double fmax = 0;               // 0 means sample_rate/2
    std::string scale = "slaney";  // slaney|htk
    std::string norm = "slaney";   // slaney|none
  } mel;

  struct Db {
    std::string scale = "power";   // power (power_to_db) | amplitude (amplitude_to_db)
    double ref = 1;
    double amin = 1e-10;
    double top_db = 80;            // < 0: no floor
  } db;

  struct Clip {
    // How the features of a dance of F frames are made from the song (music_features.hpp):
    // "frames": STFT frames 0..F−1 of the whole song (silence past its end);
    // "authors": cut the signal to int(F/fps·sr) samples, then cut or repeat the tail columns.
    std::string rule = "frames";
    bool normalize = true;         // (x − mean)/(max − min) over the clip
  } clip;

  struct Onset {
    int lag = 1;
    int n_fft = 2048;              // only for onset_strength's centring shift
    std::string aggregate = "mean";  // mean|median
  } onset;

  struct Beats {
    double start_bpm = 120;
    double tightness = 100;
    bool trim = true;
  } beats;
};

FeaturePreset exact_preset();
FeaturePreset official_preset();

// The YAML schema over `preset`'s fields (keys as in configs/audio/*.yaml).
io::ConfigSchema feature_preset_schema(FeaturePreset& preset);

// "exact" or "official" (the built-in presets), or the path of a YAML preset file, which is read
// over the exact preset; then `overrides` ("stft.hop=512"). Checked with validate_preset.
FeaturePreset load_feature_preset(const std::string& name_or_file,
                                  std::span<const std::string> overrides = {});

// Throws dancepro::Error naming the field for values out of range (non-positive rates or sizes,
// a hop of 0 when sample_rate/fps is not whole, fmax above sample_rate/2, …).
void validate_preset(const FeaturePreset& preset);

// The preset's hop in samples (sample_rate/fps when stft.hop is 0).
int preset_hop(const FeaturePreset& preset);

StftOptions stft_options(const FeaturePreset& preset);
MelOptions mel_options(const FeaturePreset& preset);
OnsetOptions onset_options(const FeaturePreset& preset);
BeatOptions beat_options(const FeaturePreset& preset);

}  // namespace dancepro::audio
