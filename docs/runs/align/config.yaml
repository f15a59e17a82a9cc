model:
  motion_enc:
    in_channels: 126
    widths: [126, 128, 128]
    strides: [1, 1, 1]
    kernel: 32
    norm: none
    activation: leaky_relu
    leaky_slope: 0.20000000000000001
  music_enc:
    in_channels: 80
    widths: [80, 128, 128]
    strides: [1, 1, 1]
    kernel: 32
    norm: none
    activation: leaky_relu
    leaky_slope: 0.20000000000000001
  transformer:
    layers: 2
    heads: 4
    feedforward: 128
    dropout: 0.5
    activation: relu
  attention:
    delta: 50
    mask_value: -100000.0
    band_symmetric: false
  use_convs: true
  use_transformer: true
loss:
  corr_w: 1.0
  margin: 1.0
  eps: 9.9999999999999995e-07
data:
  train: .device/cache/train.safetensors
  val: .device/cache/val.safetensors
  total_length: 3000
  random_crop: true
  max_dances: 0
  max_copies: 0
  max_val_copies: 0
optimiser:
  lr: 0.00029999999999999997
  beta1: 0.90000000000000002
  beta2: 0.999
  eps: 1e-08
  weight_decay: 0.0
training:
  epochs: 400
  batch_size: 64
  seed: 0
  validate_every: 1
  checkpoint_every_s: 600.0
  time_limit_s: 109.0
  stop_after_steps: 0
  device: cuda
  threads: 16
  bf16: true
