# The 19-joint BVH layout that older mocap libraries and many tools export: Hips, Chest, Chest2,
# a collar, shoulder, elbow and wrist per arm, hip, knee and ankle per leg, Neck and Head, with
# `Zrotation Xrotation Yrotation` channels. The hands and feet end in End Sites, which play the
# hand tips and toes. The collars play no role (like AIST++'s zero-length LeftShoulder, but with
# length: the canonical spine1 → left_arm bone spans the collar).
name: collar19
joints:
  hips: Hips
  left_up_leg: LeftHip
  left_leg: LeftKnee
  left_foot: LeftAnkle
  left_toe: [LeftToe, {end_site: LeftAnkle}]
  right_up_leg: RightHip
  right_leg: RightKnee
  right_foot: RightAnkle
  right_toe: [RightToe, {end_site: RightAnkle}]
  spine: Chest
  spine1: Chest2
  neck: Neck
  head: Head
  left_arm: LeftShoulder
  left_fore_arm: LeftElbow
  left_hand: LeftWrist
  left_hand_index: [LeftHand, {end_site: LeftWrist}]
  right_arm: RightShoulder
  right_fore_arm: RightElbow
  right_hand: RightWrist
  right_hand_index: [RightHand, {end_site: RightWrist}]
