// Foot-skate cleanup (`enhance --foot-lock`; DESIGN §5.6 "Inference", rebuilt on the rig): where a
// foot stands on the floor it stays put, and the leg bends to keep it there.
//
//  * Contacts, per foot, from the motion itself: frames where the ankle moves slower than the
//    authors' threshold (squared displacement 0.05 per 60-fps frame, i.e. 13.4 units/s on the
//    AIST++ skeleton) and the foot's lowest point (ankle or toe) is within 0.6 units of the floor
//    (the 5th percentile of the lowest foot joint per frame), both scaled to the skeleton by `scale` (its leg length over AIST++'s); spans
//    shorter than 3 frames are dropped.
//  * Each span holds the ankle at its mean position over the span; over the 5 frames before and
//    after, the target blends back to the motion with the authors' cubic 2t³ − 3t² + 1.
//  * The leg is solved by two-bone IK in the plane of hip, knee and target (the knee keeps its
//    side), the toe moves with the ankle, and the rotations are rebuilt from the canonical
//    positions (rotations_from_directions.hpp); a target out of reach stretches the leg straight
//    towards it.
// Everything else — the root track, the upper body, joints outside the canonical 21 — is unchanged.
#pragma once

#include <span>

#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

struct FootContacts {
  std::vector<bool> left, right;  // per frame
};

// Contacts of the canonical feet (y up, as a rig motion is).
FootContacts foot_contacts(const Motion& motion, const CanonicalJoints& canonical, double scale);

// The motion with its feet locked on their contacts. `pass_through`: as for
// rotations_from_positions.
Motion lock_feet(const Motion& motion, const CanonicalJoints& canonical, double scale,
                 std::span<const int> pass_through = {});

}  // namespace dancepro::motion
