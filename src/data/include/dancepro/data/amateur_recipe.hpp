// How an amateur copy was made: the record that makes it again (amateur_resynthesis.hpp).
//
// Key-pose augmentation (DESIGN §5.3) is decided by a few numbers per copy: the key frames, the
// spatial weight of each blended bone at each key (step 4), and where the temporal disturbance
// moved each key (step 7). Together with the professional dance they fix the copy — except for
// the augmentation's IK (step 6), which only approximates the blended positions. The training
// cache stores these recipes instead of the 3.35 M amateur frames of the train split, which do
// not fit the 64 MiB a GPU call can carry (DESIGN §3.2), and re-makes the copies on the spot.
//
// resynthesise_amateur (amateur_resynthesis.hpp) works on directions, so it reproduces the blend exactly (for a bone with
// weight S and pull u, step 5 gives the new global direction normalize(S·d + (1 − S)·u)) and
// replaces the IK by that exact answer. On the authors' 80 val copies (shared amateur_val, their
// generator, recipes from its manifest) the re-made copies lie 0.045 skeleton units PE from the
// real ones (1.3 % of the 3.315 amateur–professional gap), mean angle 1.9°, largest on the
// 0.75-unit hand bones where their 20-iteration damped IK stops short (docs/training.md).
#pragma once

#include <array>
#include <vector>

namespace dancepro::data {

inline constexpr int kRecipeBones = 20;

struct AmateurRecipe {
  // K ≥ 2 key frames of the professional dance, strictly increasing, first 0, last frames − 1.
  std::vector<int> keys;
  // Where the temporal disturbance put each key (k'_n = k_n + δ_n, sorted), strictly
  // increasing, same first and last value as `keys`. Amateur frame t shows professional frame
  // τ(t), the piecewise-linear map through (k_n, k'_n).
  std::vector<double> shifted_keys;
  // S_{n,b}: K × 20 spatial weights (key-major) by canonical bone; 1 leaves a bone unchanged.
  // Between keys they are interpolated linearly over professional frames.
  std::vector<float> weights;
  // u_b: the unit direction each bone is blended toward or away from ((0, −1, 0) for limbs,
  // (0, 1, 0) for the spine in a y-up skeleton); zero for a bone that is never blended.
  std::array<std::array<float, 3>, kRecipeBones> pull{};
};

// Throws dancepro::Error naming the first broken rule above for a dance of `frames` frames.
void validate_recipe(const AmateurRecipe& recipe, int frames);

// The professional frame shown at amateur frame t: τ(t) (DESIGN §5.3 step 7), for every t.
std::vector<double> warp_of(const AmateurRecipe& recipe, int frames);
// Its inverse, the ground truth: gt_index[j] = τ⁻¹(j), the amateur frame performing music
// frame j (the dancepro augmentation's exact inverse, without the authors' floor of the last
// value).
std::vector<double> gt_index_of(const AmateurRecipe& recipe, int frames);

}  // namespace dancepro::data
