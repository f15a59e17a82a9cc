# CMU Graphics Lab mocap as BVH (the 31-joint conversions distributed by cgspeed.com and used by
# most research code). AIST++ took its names from this skeleton, so the roles are the same
# joints; the CMU file adds LeftFingerBase (zero length, between LeftHand and LeftHandIndex1) and
# the thumbs LThumb/RThumb, which play no role and keep their rotations when rotations are
# rebuilt. The tip of the hand is LeftHandIndex1 (0.73 units past the wrist, AIST++: 0.75).
name: cmu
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
