# The 17-joint Human3.6M skeleton that video pose estimators write (VideoPose3D, MotionBERT and the
# BVH converters built on them): Hip, the right and left hip, knee and ankle ("Foot"), Spine,
# Thorax, Neck (or Nose), Head (the top of the head), shoulder, elbow and wrist per arm. It has no
# toes and no hand tips: the rig takes the ankles' and wrists' End Sites where the file has them,
# else it synthesises them (docs/skeletons.md). Spellings: the H36M names ("LHip", "LFoot") and the
# long ones of BVH exporters ("LeftHip", "LeftAnkle").
name: h36m
joints:
  hips: [Hip, Hips, Pelvis, MidHip]
  left_up_leg: [LHip, LeftHip]
  left_leg: [LKnee, LeftKnee]
  left_foot: [LFoot, LAnkle, LeftAnkle, LeftFoot]
  left_toe: [LToe, LeftToe]
  right_up_leg: [RHip, RightHip]
  right_leg: [RKnee, RightKnee]
  right_foot: [RFoot, RAnkle, RightAnkle, RightFoot]
  right_toe: [RToe, RightToe]
  spine: [Spine, Torso]
  spine1: [Thorax, Chest]
  neck: [Neck, Nose]
  head: [Head, HeadTop]
  left_arm: [LShoulder, LeftShoulder]
  left_fore_arm: [LElbow, LeftElbow]
  left_hand: [LWrist, LeftWrist]
  left_hand_index: [LHand, LeftHandTip]
  right_arm: [RShoulder, RightShoulder]
  right_fore_arm: [RElbow, RightElbow]
  right_hand: [RWrist, RightWrist]
  right_hand_index: [RHand, RightHandTip]
