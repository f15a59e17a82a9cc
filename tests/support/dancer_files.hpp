// Dancers' files as they come, made from the shared AIST++ dances: other joint names, fewer or
// more joints, End Sites for tips, other channel orders, a Z-up world, other units and rates. The
// tests of the rig and of `enhance` run on these; none is made from a test-split dance.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dancepro/motion/bvh.hpp"

namespace dancepro::test {

// A dance of the validation split in ../shared (its files end in _ch01) and its song.
struct SharedDance {
  std::string name;
  std::filesystem::path bvh, song;
};
SharedDance val_dance(int index = 0);

// The same joints under other names (names not in `names` stay).
motion::BvhFile renamed(motion::BvhFile bvh, const std::map<std::string, std::string>& names);

// Only the joints named in `keep` (the root among them), each under its nearest kept ancestor
// with its rest offset from it and, per frame, the global rotation it had, so that the kept joints
// move as before wherever the dropped ones had no length. A dropped joint below a kept one becomes
// that joint's End Site (the first such, at its rest offset) when `end_sites`; with `end_sites`
// false the file has no End Site at all.
motion::BvhFile keep_joints(const motion::BvhFile& bvh, const std::vector<std::string>& keep, bool end_sites = true);

// Every joint's rotation channels in `order` ("ZXY", "XYZ", …), the same rotations.
motion::BvhFile with_rotation_order(const motion::BvhFile& bvh, const std::string& order);

// The whole file turned so that its +y is +z (offsets, End Sites, rotations and root track): a
// Z-up capture of the same dance.
motion::BvhFile z_up(const motion::BvhFile& bvh);

// The dance turned about +y by `degrees` (the root's track and rotation): the dancer faces
// another way in the same world.
motion::BvhFile turned(const motion::BvhFile& bvh, double degrees);

// Offsets, End Sites and root positions × `factor` (other units).
motion::BvhFile scaled(motion::BvhFile bvh, double factor);

// Resampled to `fps` (motion::resample).
motion::BvhFile at_rate(const motion::BvhFile& bvh, double fps);

// The same dance with another rest pose: every joint's frame turned (a constant rotation C_j per
// joint) so that the bone to its first child, or to its End Site, lies along its +x axis, as in
// rigs whose joints are oriented along their bones. Offsets, End Sites and rotations are
// re-expressed (R'_j = C_parent⁻¹ R_j C_j): FK gives the same positions.
motion::BvhFile rest_along_x(const motion::BvhFile& bvh);

// A static reference root `name` (zero offset, never moving) above the file's root, which gets
// the dance's track in its own position channels over an unrelated OFFSET; every joint gets
// Xposition Yposition Zposition channels (its offset in every frame) before its rotations, and
// every End Site a zero offset — what some exporters write.
motion::BvhFile with_reference_root(const motion::BvhFile& bvh, const std::string& name);

// Joints added below `parent`, each with its own rotation (a slow swing about x), e.g. fingers
// or a prop.
motion::BvhFile with_extra_joints(const motion::BvhFile& bvh, const std::string& parent,
                                  const std::vector<std::string>& names);

// Layouts of other skeletons, from an AIST++ file:
// the 19-joint layout of older libraries (Hips, Chest, Chest2, collars, …; hands and feet end in
// End Sites; ZXY channels);
motion::BvhFile collar19(const motion::BvhFile& aistpp);
// the 17-joint Human3.6M layout, no End Sites (toes and hand tips must be synthesised);
motion::BvhFile h36m17(const motion::BvhFile& aistpp);
// SMPL's joint names on the 27 joints;
motion::BvhFile smpl_named(const motion::BvhFile& aistpp);
// Mixamo's names with the "mixamorig:" namespace;
motion::BvhFile mixamo_named(const motion::BvhFile& aistpp);
// one spine joint that carries the neck and the arms (AIST++'s Spine1 dropped);
motion::BvhFile one_spine(const motion::BvhFile& aistpp);
// a capture like Bandai Namco Research's: Unity's Humanoid bone names with the side as a suffix
// (Hips, Spine, Chest, Neck, Head, Shoulder_L, UpperArm_L, …, Toes_R), bones along x,
// `with_reference_root` ("joint_Root"), ZXY channels.
motion::BvhFile humanoid_suffixed(const motion::BvhFile& aistpp);

}  // namespace dancepro::test
