#include "dancepro/data/song_features.hpp"

#include <algorithm>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::data {

SongFeatures song_features(const std::string& song, const audio::Audio& audio,
                           const audio::FeaturePreset& preset) {
  if (preset.mel.n_mels != kMelBands)
    throw Error("music preset '" + preset.name + "': the networks take " +
                std::to_string(kMelBands) + " mel bands, the preset has " +
                std::to_string(preset.mel.n_mels));
  const audio::Spectrogram db = audio::preset_db(audio::preset_mel(audio, preset), preset);
  return {song, static_cast<int>(db.cols()), std::vector<float>(db.data(), db.data() + db.size())};
}

std::vector<float> dance_music_features(const SongFeatures& song, int frames,
                                        const audio::FeaturePreset& preset) {
  if (frames < 1) throw Error("a dance must have at least one frame");
  if (song.frames < 1) throw Error("song '" + song.song + "' has no music frames");
  const Eigen::Map<const audio::Spectrogram> whole(song.values.data(), kMelBands, song.frames);
  audio::Spectrogram clip;
  if (preset.clip.rule == "authors") {
    // The columns the authors' cut signal has (DESIGN §5.2 steps 2–4), then its tail repeated.
    const std::int64_t cut = audio::authors_cut_length(frames, preset.fps, preset.sample_rate);
    const auto columns = std::min<Eigen::Index>(1 + cut / audio::preset_hop(preset), song.frames);
    clip = audio::repeat_tail_to_length(whole.leftCols(columns), frames);
  } else {
    // Silence past the song's end: the dB of zero power (floored below like any other value).
    const float silence = audio::preset_db(audio::Spectrogram::Zero(1, 1), preset)(0, 0);
    clip = audio::Spectrogram::Constant(kMelBands, frames, silence);
    const auto kept = std::min<Eigen::Index>(song.frames, frames);
    clip.leftCols(kept) = whole.leftCols(kept);
  }
  if (preset.db.top_db >= 0) {
    // As audio::power_to_db computes its floor: float32(double(max) − top_db).
    const float floor_db = static_cast<float>(static_cast<double>(clip.maxCoeff()) - preset.db.top_db);
    clip = clip.cwiseMax(floor_db);
  }
  if (preset.clip.normalize) clip = audio::normalize_clip(clip);
  return std::vector<float>(clip.data(), clip.data() + clip.size());
}

}  // namespace dancepro::data
