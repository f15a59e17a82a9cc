# AIST++ as retargeted by the authors (data/global_info/aist_retarget27.bvh; DESIGN §4.1, §5.1):
# 27 joints with CMU names. The six zero-length joints (LHipJoint, RHipJoint, LowerBack, Neck,
# LeftShoulder, RightShoulder) play no role; this map resolves to the authors' chosen_joints
# [0, 2,3,4,5, 7,8,9,10, 12,13,15,16, 18,19,20,21, 23,24,25,26].
name: aistpp
joints:
  hips: Hips
  left_up_leg: LeftUpLeg
  left_leg: LeftLeg
  left_foot: LeftFoot
  left_toe: LeftToeBase
  right_up_leg: RightUpLeg
  right_leg: RightLeg
  right_foot: RightFoot
  right_toe: RightToeBase
  spine: Spine
  spine1: Spine1
  neck: Neck1
  head: Head
  left_arm: LeftArm
  left_fore_arm: LeftForeArm
  left_hand: LeftHand
  left_hand_index: LeftHandIndex1
  right_arm: RightArm
  right_fore_arm: RightForeArm
  right_hand: RightHand
  right_hand_index: RightHandIndex1
