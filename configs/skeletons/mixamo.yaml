# Mixamo characters exported to BVH (FBX → Blender → BVH and similar). Joint names carry a
# namespace ("mixamorig:Hips", "mixamorig1:Hips"), ignored when matching.
# Approximations: Mixamo has three spine joints (Spine, Spine1, Spine2) and one neck joint. The
# canonical spine1 must be the joint the clavicles and neck hang from, which is Spine2, so
# spine = Spine and Spine1 is skipped (it keeps its rotation when rotations are rebuilt, and the
# canonical spine → spine1 bone spans it). The canonical neck is Mixamo's Neck (there is no
# separate lower neck joint). The toe is LeftToeBase, the hand tip LeftHandIndex1 (the index
# knuckle); finger, HeadTop_End and LeftToe_End joints play no role.
name: mixamo
ignore_namespace: true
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
  spine1: Spine2
  neck: Neck
  head: Head
  left_arm: LeftArm
  left_fore_arm: LeftForeArm
  left_hand: LeftHand
  left_hand_index: LeftHandIndex1
  right_arm: RightArm
  right_fore_arm: RightForeArm
  right_hand: RightHand
  right_hand_index: RightHandIndex1
