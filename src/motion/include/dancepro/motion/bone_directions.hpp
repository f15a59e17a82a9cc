// Bone directions (DESIGN §4.3, §5.1 "Bone directions"; the paper's "unit local positions"), the
// DanceEnc input, and the way back to joint positions (the authors' `get_glb`).
//
// Directions are frames × 20 vectors, row-major: element t · 20 + (c − 1) is bone c, from
// canonical joint kCanonicalParents[c] to canonical joint c (c = 1…20). As 60 channels, channel
// 3(c − 1) + a holds axis a of bone c. They are in the world orientation of the positions they
// come from: root-centred, root rotation kept (the facing is inside the 60 channels).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"

namespace dancepro::motion {

inline constexpr int kBoneDirectionChannels = 3 * kCanonicalBoneCount;  // 60

// d_{t,c} = (P_{t,c} − P_{t,π(c)}) / ℓ_c from canonical positions (frames × 21; global or
// root-relative, the difference is the same). Unit vectors for rigid motions; for the authors'
// amateur data (non-unit quaternions, FK AsStored) they are not, and are kept as they are.
// Throws dancepro::Error if the positions are not whole frames or a length is not positive.
std::vector<Eigen::Vector3d> bone_directions(std::span<const Eigen::Vector3d> canonical_positions,
                                             const BoneLengths& lengths);

// The same straight from a motion: FK (`conversion`), the canonical joints, ℓ of the motion's
// skeleton (canonical_bone_lengths).
std::vector<Eigen::Vector3d> bone_directions(
    const Motion& motion, const CanonicalJoints& canonical,
    QuaternionMatrix conversion = QuaternionMatrix::Normalised);

// `get_glb` (DESIGN §5.1): each direction normalised (a zero vector gets norm 1e−9, so it stays
// zero), scaled by ℓ_c and chained from the hips at the origin along kCanonicalParents.
// Returns frames × 21 root-centred positions (entry 0 of each frame is the origin; the authors'
// torch version returns only the 20 others). Add the root track for global positions.
std::vector<Eigen::Vector3d> positions_from_directions(std::span<const Eigen::Vector3d> directions,
                                                       const BoneLengths& lengths);

}  // namespace dancepro::motion
