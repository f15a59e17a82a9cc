// Dances whose feedback is known, made from a validation dance of ../shared: the same dance
// danced late by a whole number of frames, with an arm whose movement is scaled, at another rate;
// and the beats on which the original is exactly on time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/motion/bvh.hpp"
#include "dancepro/pipeline/canonical_track.hpp"

namespace dancepro::pipeline::testing {

// Frame t shows frame t − frames of `bvh` (the first `frames` frames hold the first pose): the
// whole dance `frames` late.
motion::BvhFile delayed(const motion::BvhFile& bvh, int frames);

// Every offset below `joint` (its children's, theirs, End Sites) × `factor`: the path of each
// joint below it, relative to it, scaled by `factor` about it, whatever the rotations.
motion::BvhFile limb_scaled(const motion::BvhFile& bvh, const std::string& joint, double factor);

// The canonical track of an AIST++ file.
CanonicalTrack aistpp_track(const motion::BvhFile& bvh);

// Kinematic beats of `track` (60 fps) in [first, last] with no other kinematic beat within `gap`
// frames: beats on which the dance is exactly on time, and on which a copy of it `gap` − 1 or
// fewer frames late finds no nearer beat of its own.
std::vector<int> isolated_kinematic_beats(const CanonicalTrack& track, int first, int last, int gap);

// DIR/manifest.json: the first `count` items of ../shared/data/amateur_val (paths made absolute;
// their BVHs in test::amateur_val_bvh_dir()).
std::filesystem::path small_amateur_manifest(const std::filesystem::path& dir, int count);

// What enhance would write if it made each dance of `manifest` into its professional exactly:
// DIR/NAME.bvh a copy of the professional, DIR/NAME.alignment.npy of its gt_index. The feedback
// of such a set knows the answer: the path's offsets are the ground truth's.
void professional_predictions(const std::filesystem::path& manifest, const std::filesystem::path& dir);

}  // namespace dancepro::pipeline::testing
