// Back to rotations, analytically (DESIGN §4.3): from the 21 canonical joints' bone directions
// (or positions), local rotations for the dancer's own skeleton whose FK puts its canonical
// joints there. This is how `enhance` writes the network's output onto the input's skeleton.
//
// Why this, and not the authors' damped Jacobian IK (jacobian_ik.hpp), is the default: it is
// exact — for targets that a rigid skeleton can reach (directions of a real motion of this
// skeleton), FK of the result reproduces them to rounding, where 20 or 50 damped iterations leave
// residuals; it is one pass per frame rather than iterations of a linear solve (tens of times
// faster); and it keeps each joint's twist about its bone from a reference motion — directions
// carry no twist, and a Jacobian solve spreads it arbitrarily over the chain.
//
// Per frame, top-down over the skeleton, every joint starts from the reference's local rotation:
//  * canonical joints with no canonical child (toes, head, hand tips) and joints outside the
//    canonical 21 keep it (but see the last point);
//  * a canonical joint with one canonical child turns by the smallest rotation (swing) that
//    aims the child at its target; the child is reached through the skipped joints between them
//    (zero-length in AIST++/CMU), with their rotations; the twist about the bone is the
//    reference's;
//  * a canonical joint with several canonical children (the hips: both legs and the spine;
//    spine1: the neck and both clavicles) takes the rotation that fits all of them best in least
//    squares (Kabsch, via a 3×3 SVD); for consistent targets the fit is exact;
//  * where such a fit is not exact (a network's output need not be rigid, or the reference's
//    skipped joints are turned differently from the target's),
//    the skipped joint nearest each bone's end that has a single child (AIST++'s zero-length
//    LHipJoint, RHipJoint, LowerBack, Neck, LeftShoulder, RightShoulder; SMPL's collars) turns by
//    the swing that the fit missed, so that every bone lands exactly; for consistent targets
//    that swing is the identity and these joints keep the reference's rotations as well.
// Each bone is aimed from where its parent actually is at the target *position* (the directions
// chained from the hips with the bone lengths, as `get_glb` does), so an inconsistent input
// leaves errors that do not accumulate down the chain.
//
// `pass_through` lists canonical joints that have no rotation of their own (a rig's synthesised
// middle spine or neck joint, canonical_rig.hpp): they keep the reference's rotation, and the
// bone from their canonical parent to their canonical child is aimed as one, at the child's
// target.
#pragma once

#include <Eigen/Core>
#include <span>

#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

// `reference`: the skeleton to solve for, and per frame the rotations that give the twists and
// the joints outside the 21 (e.g. the dancer's input, or the motion the directions came from).
// `directions`: reference.frames × 20 bone directions (bone_directions.hpp layout); their
// lengths do not matter: each is scaled to the length of its bone in the reference's frame (ℓ
// of canonical_bone_lengths, unless the bone spans skipped joints with length, such as
// Mixamo's Spine1, whose rotation the reference gives). Returns `reference` with new rotations
// (unit, each in the hemisphere of the reference's); root positions, fps and skeleton unchanged.
// Throws dancepro::Error when the frame counts differ.
Motion rotations_from_directions(const Motion& reference, const CanonicalJoints& canonical,
                                 std::span<const Eigen::Vector3d> directions,
                                 std::span<const int> pass_through = {});

// The same from target positions of the 21 canonical joints (reference.frames × 21, global or
// root-relative: only their differences from the hips are used).
Motion rotations_from_positions(const Motion& reference, const CanonicalJoints& canonical,
                                std::span<const Eigen::Vector3d> canonical_positions,
                                std::span<const int> pass_through = {});

}  // namespace dancepro::motion
