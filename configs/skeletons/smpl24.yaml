# SMPL's 24 body joints as BVH (SMPL/AMASS → BVH converters), under either spelling of the joint
# names: the meshcapade/SMPL-model spelling ("Pelvis", "L_Hip", "Spine1", "L_Collar", …) or the
# smplx package's ("pelvis", "left_hip", "spine1", "left_collar", …) — which SMPL-X and SMPL+H
# files use for their body joints too. SMPL-X has no hand joint past the wrist but fingers: its
# hand tip is the middle finger's first joint (left_middle1), else the index's.
# Approximations: SMPL has three spine joints (Spine1, Spine2, Spine3); the canonical spine1 must
# be the one that the collars and neck hang from, Spine3, and the canonical spine is Spine1, the
# lower one (AIST++'s Spine sits halfway up the torso; SMPL's Spine1 is at about 0.4 of the
# pelvis → Spine3 height, Spine2 at about 0.8). Spine2 and the collars play no role (the collars
# correspond to AIST++'s zero-length LeftShoulder/RightShoulder; here they have length, so the
# canonical spine1 → left_arm bone spans the collar). The toe is L_Foot (SMPL's toe joint), the
# hand tip L_Hand (SMPL's hand joint, past the wrist L_Wrist).
name: smpl24
joints:
  hips: [Pelvis, pelvis]
  left_up_leg: [L_Hip, left_hip]
  left_leg: [L_Knee, left_knee]
  left_foot: [L_Ankle, left_ankle]
  left_toe: [L_Foot, left_foot]
  right_up_leg: [R_Hip, right_hip]
  right_leg: [R_Knee, right_knee]
  right_foot: [R_Ankle, right_ankle]
  right_toe: [R_Foot, right_foot]
  spine: [Spine1, spine1]
  spine1: [Spine3, spine3]
  neck: [Neck, neck]
  head: [Head, head]
  left_arm: [L_Shoulder, left_shoulder]
  left_fore_arm: [L_Elbow, left_elbow]
  left_hand: [L_Wrist, left_wrist]
  left_hand_index: [L_Hand, left_hand, left_middle1, left_index1]
  right_arm: [R_Shoulder, right_shoulder]
  right_fore_arm: [R_Elbow, right_elbow]
  right_hand: [R_Wrist, right_wrist]
  right_hand_index: [R_Hand, right_hand, right_middle1, right_index1]
