# Key-pose augmentation (DESIGN §5.3): the defaults of the paper and of the authors' released code
# (generate_long_seq_dataset.py). `augment --dump-config` prints this with any overrides applied;
# `quirks: authors` with `rng: numpy` and --seed 0 reproduces the authors' generator (DESIGN §9).
beats:
  # motion beat where some joint turns: min over joints of cos(turn) below this
  threshold: -0.5
  # frames: a beat must follow the previous one by more
  min_gap: 60
keys:
  # frames per key point (the authors' beat_pad)
  spacing: 180
  # at least this many key points (first and last frame included)
  min_count: 4
spatial:
  # blend limb and spine bones toward standing, then IK
  enabled: true
  # key-point weight = alpha*tanh(U(-3,3)) + beta
  alpha: 1.1
  # the centre of the weights, and the side the sign trick splits at
  beta: 1.3
  # bones (named by child joint) blended toward -up
  limb_joints: [LeftLeg, LeftFoot, LeftToeBase, RightLeg, RightFoot, RightToeBase, LeftForeArm, LeftHand, LeftHandIndex1, RightForeArm, RightHand, RightHandIndex1]
  # bones (named by child joint) blended toward +up
  spine_joints: [Spine, Spine1, Neck1, Head]
  # the skeleton's up axis
  up: [0, 1, 0]
ik:
  # Jacobian IK iterations per frame
  iterations: 20
  # Jacobian IK damping (lambda = damping / 1.001)
  damping: 4.0
temporal:
  # shift the inner key points and warp time
  enabled: true
  # frames: shift = alpha*tanh(U(-3,3)) + beta
  alpha: 50.0
  # frames: the mean shift
  beta: 0.0
  # skip a dance whose shifts are rejected this often
  max_draws: 1000
# whose interpolation and checks to use (DESIGN 9) (dancepro|authors)
quirks: dancepro
# random stream: per-copy hashed seeds, or the authors' np.random.seed(seed+1000k+index) (dancepro|numpy)
rng: dancepro
# digits after the point in the written BVH (the authors wrote 4)
bvh_decimals: 6
