// A song through a FeaturePreset: the whole-song features (what `features --music` writes) and
// the features of one dance, which is what the dataset and training code give the music encoder.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dancepro/audio/beat_track.hpp"
#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/audio/spectrogram.hpp"

namespace dancepro::audio {

// The song at the preset's sample rate (resampled with libsoxr when it differs).
Audio to_preset_rate(const Audio& song, const FeaturePreset& preset);

// Whole-song features, each from the one before: mel power (n_mels × frames), its dB scale, the
// onset envelope of the dB (one value per frame), the beats of that envelope.
Spectrogram preset_mel(const Audio& song, const FeaturePreset& preset);
Spectrogram preset_db(const Spectrogram& mel, const FeaturePreset& preset);
std::vector<float> preset_onset(const Spectrogram& db, const FeaturePreset& preset);
BeatTrack preset_beats(std::span<const float> onset, const FeaturePreset& preset);

// The music features of a dance of `dance_frames` frames (at preset.fps) that starts with the
// song: an n_mels × dance_frames matrix, column t for motion frame t.
//
// clip.rule "authors" (official; DESIGN §5.2 steps 2–6): the signal is cut to int(F/fps·sr)
//   samples (in float64, as the authors' Python), its mel computed, cut to F columns or extended
//   by a copy of its last F − n columns (repeated while that is still short, which only happens
//   when the song is under half the dance), then dB and normalisation over the clip. Because hop
//   736 is not 60 fps, column t lies t/735 frames late (3.9 frames at F = 2878), as the authors'.
// clip.rule "frames" (exact): columns 0..F−1 of the whole song's mel, so column t is centred on
//   motion frame t's time t/fps exactly and sees the real signal on both sides of it; a song
//   shorter than the dance continues as silence (mel power 0, i.e. the dB floor); then dB
//   (top_db relative to the clip's maximum) and normalisation over the clip, as the authors do.
// Padding to a batch length T̄ (§5.2 step 7) is the dataset's job, not this function's.
// Throws dancepro::Error for dance_frames < 1 or a song too short for one STFT window.
Spectrogram music_features_for_dance(const Audio& song, const FeaturePreset& preset,
                                     std::int64_t dance_frames);

// int(F/fps·sr), computed as the authors' Python computes it (F/fps first, in float64); for
// 217 of the lengths 400–2,999 at 60 fps and 44.1 kHz it is 735F − 1.
std::int64_t authors_cut_length(std::int64_t dance_frames, double fps, double sample_rate);

// The authors' length reconciliation: the first `frames` columns, or all columns followed by a
// copy of the last (frames − n) — repeated until `frames` columns when frames − n > n.
Spectrogram repeat_tail_to_length(const Spectrogram& mel, std::int64_t frames);

}  // namespace dancepro::audio
