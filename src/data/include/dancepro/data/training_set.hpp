// A DanceSet with each pair's network inputs worked out once — what batches are cut from.
//
// The MotionEnc input is normalised by maxima over the whole copy and the MusicEnc input over
// the whole clip (DESIGN §5.1, §5.2), so both are made here at full length, before any crop.
#pragma once

#include <vector>

#include "dancepro/data/alignment.hpp"
#include "dancepro/data/dance_set.hpp"

namespace dancepro::data {

struct TrainingSet {
  DanceSet dances;  // every amateur copy has its directions (made on the spot if need be)
  // Per professional dance: its MusicEnc input, frames × 80 (dance_music_features).
  std::vector<std::vector<float>> music;
  // Per amateur copy: its MotionEnc input, frames × 126 (motion::motion_features of the copy's
  // global canonical positions: its root track plus its directions chained with the bone
  // lengths, get_glb).
  std::vector<std::vector<float>> motion_features;
  // Per amateur copy: the ground-truth alignment Gᵀ from its gt_index.
  std::vector<SparseAlignment> gt_alignment;

  int size() const { return static_cast<int>(dances.amateurs.size()); }
  int frames(int example) const;  // the copy's (= its professional's) frame count
};

// Makes every copy that has a recipe but no directions (resynthesise_amateur), on `threads`
// threads (0 = all cores).
void make_missing_amateurs(DanceSet& set, int threads = 0);

// Makes the amateurs that are still recipes, then the inputs above, on `threads` threads
// (0 = all cores). Throws dancepro::Error for a copy whose song is missing or whose arrays
// disagree with its professional's frame count.
TrainingSet prepare_training_set(DanceSet dances, int threads = 0);

// Which part of a set to train on: at most `max_dances` professional dances (0 = all), spread
// evenly over the set's order so that every genre stays in, and at most `max_copies` copies of
// each (0 = all, lowest k first). Songs no kept dance uses are dropped.
DanceSet select_subset(DanceSet set, int max_dances, int max_copies);

// Adds every professional dance as a copy of itself (k = 0, named <professional>_0, the identity
// gt_index), after all the amateur copies: examples that teach the networks to leave a dance that
// needs no repair alone — a professional dance with its own song (issue 15; data.professional_copies).
void add_professional_copies(DanceSet& set);

}  // namespace dancepro::data
