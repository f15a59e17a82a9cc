# Enhancement stage (DESIGN §5.4, §5.6), as `train-enhance --dump-config` prints it: the authors' network
# (model: nn::enhance_net_schema) and schedule — 100 epochs on the ground truth, then 100 on the
# alignment network's DTW paths (finetune.*: set finetune.alignment_model to train-align's model).
# Batches: data.layout bucketed (the same epochs and loss, a third of the padded frames; docs/training.md §6);
# data.layout=padded is the authors' layout. Ablations (Table 2): model.alignment, model.use_convs, model.use_transformer. Ours: model.residual.
model:
  dance_enc:
    # input channels (60 bone-direction channels); must match the features
    in_channels: 60
    # output channels of each conv block
    widths: [64, 128, 256]
    # stride of each conv block
    strides: [2, 2, 2]
    # conv kernel size (reflection padding (k-1)/2 left, k/2 right)
    kernel: 32
    # norm after each conv (none|batch|instance)
    norm: none
    # activation after each conv (relu|leaky_relu)
    activation: relu
    # negative slope of leaky_relu
    leaky_slope: 0.20000000000000001
  transformer:
    # post-norm encoder layers
    layers: 2
    # attention heads (must divide d)
    heads: 4
    # hidden width of the feed-forward block
    feedforward: 256
    # dropout on attention probabilities, sublayer outputs and feed-forward
    dropout: 0.10000000000000001
    # feed-forward activation (relu|gelu)
    activation: relu
  attention:
    # band half-width in frames at full resolution
    delta: 50
    # additive score outside the band (the authors' -1e5)
    mask_value: -100000.0
    # true: |i-j| < delta (the paper); false: j-i in [-delta, delta-1] (the code)
    band_symmetric: false
  decoder:
    # output channels of each decoder layer; the last is the output
    widths: [128, 64, 60]
    # linear upsampling factor before each decoder layer
    scales: [2, 2, 2]
  # false: a per-frame Linear and frame averaging replace DanceEnc's convs (the paper's Transformer-only DanceEnc)
  use_convs: true
  # false: DanceEnc's convs alone (the paper's ConvNet-only DanceEnc)
  use_transformer: true
  # the warp it is trained and run with: dtw (the paper's model), best_match (W/O DTW) or none (W/O Alignment: the identity) (dtw|best_match|none)
  alignment: dtw
  # true: the decoder's output is added to the amateur directions warped into music time (ours, not the authors'; it starts as the warp)
  residual: false
loss:
  # weight of the L1 loss on directions
  rec_w: 1.0
  # weight of the velocity loss on FK positions (the authors' README: 1)
  velo_w: 1.0
data:
  # training cache (make-cache), a safetensors file
  train: .device/cache/train.safetensors
  # validation cache
  val: .device/cache/val.safetensors
  # frames per training pair: padded or cropped to this (the authors: 3000)
  total_length: 3000
  # crop longer pairs at a random offset per epoch (false: keep their start)
  random_crop: true
  # bucketed: batches of similar lengths, each padded only as far as it needs, the loss still the authors' at total_length; padded: the authors' batches, all padded to total_length (bucketed|padded)
  layout: bucketed
  # bucketed: batches per pool of shuffled pairs that is sorted by length
  bucket_pool: 16
  # train on at most this many professional dances, spread evenly (0: all)
  max_dances: 0
  # amateur copies per professional dance (0: all, the authors: 4)
  max_copies: 0
  # also train on every professional dance as its own copy, timed as itself (ours; the authors train on amateur copies only)
  professional_copies: false
  # validate on at most this many copies, spread evenly (0: all)
  max_val_copies: 0
optimiser:
  # Adam learning rate (no schedule)
  lr: 0.0001
  # Adam beta1
  beta1: 0.90000000000000002
  # Adam beta2
  beta2: 0.999
  # Adam epsilon
  eps: 1e-08
  # L2 penalty (the authors: none)
  weight_decay: 0.0
training:
  # epochs over the training pairs
  epochs: 100
  # pairs per step (the last batch may be smaller)
  batch_size: 64
  # seeds the weights, data order, crops, dropout and triplet negatives
  seed: 0
  # epochs between validations (0: only after the last epoch)
  validate_every: 20
  # seconds between 'last' checkpoints inside an epoch
  checkpoint_every_s: 600.0
  # stop cleanly with a checkpoint after this many seconds; resume later (0: none)
  time_limit_s: 0.0
  # stop cleanly with a checkpoint after this many steps of this process (0: none)
  stop_after_steps: 0
  # cpu, cuda or cuda:N
  device: cpu
  # LibTorch intra-op threads (0: all cores)
  threads: 0
  # bf16 autocast of the forward pass on CUDA
  bf16: true
  # a model file of this network whose weights start a new run ("": random init)
  init_model: ""
  # data-parallel runs: seconds a rank waits for the others (a step, rank 0's validation) before failing
  dist_timeout_s: 1800.0
finetune:
  # epochs on the alignment network's DTW paths after training.epochs (0: none)
  epochs: 100
  # the alignment network (train-align's model.safetensors); also gives the pipeline's validation PoseError
  alignment_model: ""
  # where the DTW paths are computed (auto|cpu|cuda)
  dtw: auto
  # another run's finetune_paths.safetensors (same alignment network) to reuse when it holds these copies and this method ("": compute them)
  paths_file: ""
