# Unity's Humanoid avatar bones (HumanBodyBones: Hips, Spine, Chest, UpperChest, Neck, Head,
# LeftShoulder, LeftUpperArm, LeftLowerArm, LeftHand, LeftUpperLeg, LeftLowerLeg, LeftFoot,
# LeftToes, …), as game and VTuber pipelines export them, and the same names with the side as a
# suffix ("UpperArm_L", "Foot_R"), as in Bandai Namco Research's motion dataset.
# Approximations: the canonical spine1 must be the joint the shoulders and neck hang from, which
# is UpperChest where the rig has one, else Chest; spine is Spine. The shoulders (clavicles) play
# no role. The hand tip is the index finger's first joint where there are fingers, else the
# hand's End Site where it has length, else it is synthesised along the forearm.
name: humanoid
joints:
  hips: Hips
  left_up_leg: [LeftUpperLeg, UpperLeg_L]
  left_leg: [LeftLowerLeg, LowerLeg_L]
  left_foot: [LeftFoot, Foot_L]
  left_toe: [LeftToes, Toes_L]
  right_up_leg: [RightUpperLeg, UpperLeg_R]
  right_leg: [RightLowerLeg, LowerLeg_R]
  right_foot: [RightFoot, Foot_R]
  right_toe: [RightToes, Toes_R]
  spine: Spine
  spine1: [UpperChest, Chest]
  neck: Neck
  head: Head
  left_arm: [LeftUpperArm, UpperArm_L]
  left_fore_arm: [LeftLowerArm, LowerArm_L]
  left_hand: [LeftHand, Hand_L]
  left_hand_index: [LeftIndexProximal, IndexProximal_L]
  right_arm: [RightUpperArm, UpperArm_R]
  right_fore_arm: [RightLowerArm, LowerArm_R]
  right_hand: [RightHand, Hand_R]
  right_hand_index: [RightIndexProximal, IndexProximal_R]
