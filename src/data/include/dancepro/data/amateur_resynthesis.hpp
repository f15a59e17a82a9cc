// Making an amateur copy again from its recipe (amateur_recipe.hpp), in bone-direction space:
// the step that needs both the recipe and the dances it turns into (dance_set.hpp), kept apart
// so that neither of those two headers needs the other's types.
#pragma once

#include "dancepro/data/amateur_recipe.hpp"
#include "dancepro/data/dance_set.hpp"

namespace dancepro::data {

// The copy made from `professional` by `recipe` (validated first): for amateur frame t with
// τ(t) = s, a = ⌊s⌋, b = ⌈s⌉, each bone direction is the slerp, at s − a, of the blended
// professional directions of frames a and b (the direction-space counterpart of dancepro's
// quaternion slerp), and the root is the lerp of the professional roots. Fills `directions`,
// `root_positions` and `gt_index` of `copy`; its other fields are left as they are.
void resynthesise_amateur(const ProfessionalDance& professional, const AmateurRecipe& recipe,
                          AmateurCopy& copy);

}  // namespace dancepro::data
