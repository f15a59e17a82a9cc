#include "dancepro/audio/music_features.hpp"

#include <algorithm>
#include <string>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/decibels.hpp"
#include "dancepro/audio/mel_spectrogram.hpp"
#include "dancepro/audio/resample.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

std::optional<double> top_db_of(const FeaturePreset& p) {
  return p.db.top_db >= 0 ? std::optional<double>(p.db.top_db) : std::nullopt;
}

Spectrogram mel_of_samples(std::span<const float> samples, const FeaturePreset& p) {
  return mel_spectrogram(samples, p.sample_rate, stft_options(p), mel_options(p));
}

Spectrogram finish_clip(const Spectrogram& mel, const FeaturePreset& p) {
  const Spectrogram db = preset_db(mel, p);
  return p.clip.normalize ? normalize_clip(db) : db;
}

}  // namespace

Audio to_preset_rate(const Audio& song, const FeaturePreset& preset) {
  if (song.sample_rate == preset.sample_rate) return song;
  return resample(song, preset.sample_rate);
}

Spectrogram preset_mel(const Audio& song, const FeaturePreset& preset) {
  if (song.sample_rate == preset.sample_rate) return mel_of_samples(song.samples, preset);
  return mel_of_samples(resample(song.samples, song.sample_rate, preset.sample_rate), preset);
}

Spectrogram preset_db(const Spectrogram& mel, const FeaturePreset& p) {
  if (p.db.scale == "amplitude") return amplitude_to_db(mel, p.db.ref, p.db.amin, top_db_of(p));
  return power_to_db(mel, p.db.ref, p.db.amin, top_db_of(p));
}

std::vector<float> preset_onset(const Spectrogram& db, const FeaturePreset& preset) {
  return onset_strength(db, onset_options(preset));
}

BeatTrack preset_beats(std::span<const float> onset, const FeaturePreset& preset) {
  return beat_track(onset, preset.sample_rate, preset_hop(preset), beat_options(preset));
}

std::int64_t authors_cut_length(std::int64_t dance_frames, double fps, double sample_rate) {
  return static_cast<std::int64_t>(static_cast<double>(dance_frames) / fps * sample_rate);
}

Spectrogram repeat_tail_to_length(const Spectrogram& mel, std::int64_t frames) {
  if (mel.cols() == 0) throw Error("cannot extend a spectrogram with no frames");
  if (mel.cols() >= frames) return mel.leftCols(frames);
  Spectrogram out = mel;
  while (out.cols() < frames) {
    // mel = concatenate(mel, mel[:, -(frames − n):]) — all of mel when frames − n exceeds it.
    const Eigen::Index tail = std::min<Eigen::Index>(frames - out.cols(), out.cols());
    Spectrogram longer(out.rows(), out.cols() + tail);
    longer << out, out.rightCols(tail);
    out = std::move(longer);
  }
  return out;
}

Spectrogram music_features_for_dance(const Audio& song, const FeaturePreset& preset,
                                     std::int64_t dance_frames) {
  if (dance_frames < 1)
    throw Error("a dance must have at least one frame, got " + std::to_string(dance_frames));
  const Audio audio = to_preset_rate(song, preset);

  if (preset.clip.rule == "authors") {
    // DESIGN §5.2 steps 2–6.
    const std::int64_t cut = std::min<std::int64_t>(
        authors_cut_length(dance_frames, preset.fps, preset.sample_rate),
        static_cast<std::int64_t>(audio.samples.size()));
    const std::span<const float> head(audio.samples.data(), static_cast<std::size_t>(cut));
    return finish_clip(repeat_tail_to_length(mel_of_samples(head, preset), dance_frames), preset);
  }

  // "frames": column t is STFT frame t of the whole song; past its end, silence.
  const Spectrogram mel = mel_of_samples(audio.samples, preset);
  Spectrogram clip = Spectrogram::Zero(mel.rows(), dance_frames);
  const Eigen::Index kept = std::min<Eigen::Index>(mel.cols(), dance_frames);
  clip.leftCols(kept) = mel.leftCols(kept);
  return finish_clip(clip, preset);
}

}  // namespace dancepro::audio
