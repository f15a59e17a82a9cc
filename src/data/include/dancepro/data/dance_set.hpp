// The training data in memory: professional dances, their songs' music features, and amateur
// copies paired with them — what the training cache stores (cache.hpp) and what the batches
// are cut from (batch.hpp).
//
// Everything here is in the canonical 21-joint representation of DESIGN §4.3: 20 bone
// directions per frame (the DanceEnc input), the root track, and the 20 bone lengths ℓ_b that
// turn directions back into root-centred positions (`get_glb`, §5.1). Arrays are frame-major
// (`directions[t * 60 + 3b + a]`: bone b = 0…19 is canonical joint b + 1, axis a = x, y, z),
// 60 fps, file units.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/data/amateur_recipe.hpp"

namespace dancepro::data {

inline constexpr int kBoneCount = 20;                  // canonical joints 1…20
inline constexpr int kDirectionChannels = 3 * kBoneCount;  // DanceEnc input, DESIGN §5.1
inline constexpr int kMotionFeatureChannels = 126;     // MotionEnc input, 21 joints × 6
inline constexpr int kMelBands = 80;                   // MusicEnc input, DESIGN §5.2

// Bone b runs from canonical joint kBoneParentJoint[b] to canonical joint b + 1 (DESIGN §4.2's
// 21-parents; joint 0 is the root).
inline constexpr std::array<int, kBoneCount> kBoneParentJoint = {0, 1, 2, 3, 0, 5, 6, 7, 0, 9,
                                                                 10, 11, 10, 13, 14, 15, 10, 17,
                                                                 18, 19};

// A professional dance: the training target and the source of its amateur copies.
struct ProfessionalDance {
  std::string name;  // AIST++ name, e.g. gBR_sBM_cAll_d04_mBR0_ch01
  std::string song;  // song id (augment::aistpp_song_id of the name), key into DanceSet::songs
  int frames = 0;
  std::array<float, kBoneCount> bone_lengths{};  // ℓ_b, file units
  std::vector<float> directions;                 // frames × 60, unit vectors
  std::vector<float> root_positions;             // frames × 3, global root translation
};

// The music of one song at the motion frame rate: frames × 80, the song-level matrix from
// which each dance's MusicEnc input is cut (song_features.hpp).
struct SongFeatures {
  std::string song;
  int frames = 0;
  std::vector<float> values;  // frames × 80, band-minor
};

// An amateur copy of a professional dance, in the professional's skeleton.
struct AmateurCopy {
  std::string name;       // <professional name>_<k>
  int professional = -1;  // index into DanceSet::professionals
  int copy = 0;           // k, 1-based
  // Ground-truth alignment (DESIGN §6.7): gt_index[j] is the fractional amateur frame that
  // performs music (= professional) frame j; one value per professional frame.
  std::vector<double> gt_index;
  // How the copy was made, when known. A copy with a recipe but no directions is made on the
  // spot by resynthesise_amateur (amateur_resynthesis.hpp).
  std::optional<AmateurRecipe> recipe;
  std::vector<float> directions;      // frames × 60 (empty until made)
  std::vector<float> root_positions;  // frames × 3 (empty until made)
};

struct DanceSet {
  // The preset the song features were computed with (song_features.hpp).
  audio::FeaturePreset music_preset = audio::exact_preset();
  std::vector<ProfessionalDance> professionals;
  std::vector<SongFeatures> songs;
  std::vector<AmateurCopy> amateurs;

  // Index of the song called `song` in `songs`, or -1.
  int find_song(const std::string& song) const;
  // Index of the professional dance called `name`, or -1.
  int find_professional(const std::string& name) const;
};

// Moves `from`'s dances, songs and copies into `into` (e.g. two `augment` runs over two halves of
// a split). Songs present in both are kept once. Throws dancepro::Error if a professional dance
// is in both, or the two were made with different music presets.
void append_set(DanceSet& into, DanceSet from);

}  // namespace dancepro::data
