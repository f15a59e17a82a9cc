// Geometric features of a whole dance (DESIGN §6.5), the input of FID_g: the 32 boolean
// relational features of the AIST++ extractor (`aist_plusplus/features/manual.py`, Müller-style,
// from fairmotion), evaluated on every frame f = 1 … T−1 against frame f−1 and averaged, so each
// dimension is the fraction of frames on which the relation holds.
//
// The thresholds are in SMPL metres (multiples of the SMPL template's humerus length, shoulder
// width and hip width), so positions are scaled first: global positions (frames × joints,
// row-major, skeleton units, y up) × `metres_per_unit`, read at the joints of an SmplJointMap.
// Like the reference we keep its quirks: τ = 1/120 s although the data are 60 fps, and `move`
// ignores its fourth joint.
#pragma once

#include <Eigen/Core>
#include <span>

#include "dancepro/eval/smpl_joint_map.hpp"

namespace dancepro::eval {

inline constexpr int kGeometricFeatureCount = 32;

// Needs at least 2 frames; throws dancepro::Error on bad shapes or a map index out of range.
Eigen::VectorXd geometric_features(std::span<const Eigen::Vector3d> positions, int joint_count,
                                   const SmplJointMap& map, double metres_per_unit);

}  // namespace dancepro::eval
