# FID_g joints (DESIGN §6.5): the canonical role (configs/skeletons/*.yaml, motion/canonical.hpp)
# that plays each of the 24 SMPL joints of the AIST++ geometric features, in their order. This is
# dancepro's default (eval::default_smpl_roles); pass a changed copy with `eval --fid-g-joints`.
# On AIST++ it is DESIGN §6.5's map: belly = Spine, spine = chest = Spine1, neck = Neck1,
# lshoulder = LeftArm, lwrist = LeftHand, lhand = LeftHandIndex1. The inner shoulders are the
# zero-length LeftShoulder/RightShoulder there, which sit on Spine1; no feature reads them.
smpl:
  root: hips
  lhip: left_up_leg
  rhip: right_up_leg
  belly: spine
  lknee: left_leg
  rknee: right_leg
  spine: spine1
  lankle: left_foot
  rankle: right_foot
  chest: spine1
  ltoes: left_toe
  rtoes: right_toe
  neck: neck
  linshoulder: spine1
  rinshoulder: spine1
  head: head
  lshoulder: left_arm
  rshoulder: right_arm
  lelbow: left_fore_arm
  relbow: right_fore_arm
  lwrist: left_hand
  rwrist: right_hand
  lhand: left_hand_index
  rhand: right_hand_index
