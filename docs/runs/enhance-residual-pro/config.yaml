model:
  dance_enc:
    in_channels: 60
    widths: [64, 128, 256]
    strides: [2, 2, 2]
    kernel: 32
    norm: none
    activation: relu
    leaky_slope: 0.20000000000000001
  transformer:
    layers: 2
    heads: 4
    feedforward: 256
    dropout: 0.10000000000000001
    activation: relu
  attention:
    delta: 50
    mask_value: -100000.0
    band_symmetric: false
  decoder:
    widths: [128, 64, 60]
    scales: [2, 2, 2]
  use_convs: true
  use_transformer: true
  alignment: dtw
  residual: true
loss:
  rec_w: 1.0
  velo_w: 1.0
data:
  train: .device/cache/train.safetensors
  val: .device/cache/val.safetensors
  total_length: 512
  random_crop: true
  layout: bucketed
  bucket_pool: 16
  max_dances: 0
  max_copies: 0
  professional_copies: true
  max_val_copies: 0
optimiser:
  lr: 0.00029999999999999997
  beta1: 0.90000000000000002
  beta2: 0.999
  eps: 1e-08
  weight_decay: 0.0
training:
  epochs: 0
  batch_size: 8
  seed: 0
  validate_every: 1
  checkpoint_every_s: 600.0
  time_limit_s: 4200.0
  stop_after_steps: 0
  device: cpu
  threads: 1
  bf16: true
  init_model: build/exp/res-gt-e12.safetensors
  dist_timeout_s: 1800.0
finetune:
  epochs: 40
  alignment_model: data/models/align.safetensors
  dtw: auto
  paths_file: build/train/runs/enhance-ft/finetune_paths.safetensors
