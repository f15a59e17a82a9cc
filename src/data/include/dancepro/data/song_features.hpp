// The music side of a training pair, made from what the cache stores per song.
//
// The MusicEnc input of a dance (audio::music_features_for_dance) depends on the dance's length:
// the dB floor (top_db below the clip's maximum) and the normalisation are taken over the clip.
// Storing it per dance would cost 67 MB for the train split, so the cache stores one matrix per
// song — its preset dB over the whole song, 8.8 MB as uint8 — and each dance's input is finished
// from it here. Because every floor of a clip lies at or above the song's floor, re-flooring the
// song's dB at the clip's maximum minus top_db gives exactly the clip's dB:
//  * clip rule "frames" (the exact preset): identical to music_features_for_dance (up to the
//    cache's 8-bit rounding, ≤ 0.16 dB before normalisation);
//  * clip rule "authors" (the official preset): the authors cut the *signal* to the dance, so
//    their last STFT column sees reflect padding where the song has music; that one column
//    (before the tail repetition) differs, all others are identical.
#pragma once

#include <string>
#include <vector>

#include "dancepro/audio/decode.hpp"
#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/dance_set.hpp"

namespace dancepro::data {

// The preset's dB spectrogram of the whole song (audio::preset_db of preset_mel), frames × 80.
// Throws dancepro::Error if the preset does not have 80 mel bands.
SongFeatures song_features(const std::string& song, const audio::Audio& audio,
                           const audio::FeaturePreset& preset);

// The MusicEnc input of a dance of `frames` frames that starts with the song: frames × 80, frame
// t at row t (see above for how it relates to audio::music_features_for_dance).
std::vector<float> dance_music_features(const SongFeatures& song, int frames,
                                        const audio::FeaturePreset& preset);

}  // namespace dancepro::data
