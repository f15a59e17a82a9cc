# Alignment stage (DESIGN §5.4, §5.6). The model section is dump_config of nn::align_net_schema:
# the authors' network at its defaults. Data and optimiser sections come with the training tools.
model:
  motion_enc:
    # input channels (126 motion features); must match the features
    in_channels: 126
    # output channels of each conv block
    widths: [126, 128, 128]
    # stride of each conv block
    strides: [1, 1, 1]
    # conv kernel size (reflection padding (k-1)/2 left, k/2 right)
    kernel: 32
    # norm after each conv (none|batch|instance)
    norm: none
    # activation after each conv (relu|leaky_relu)
    activation: leaky_relu
    # negative slope of leaky_relu
    leaky_slope: 0.20000000000000001
  music_enc:
    # input channels (80 mel bands); must match the features
    in_channels: 80
    # output channels of each conv block
    widths: [80, 128, 128]
    # stride of each conv block
    strides: [1, 1, 1]
    # conv kernel size (reflection padding (k-1)/2 left, k/2 right)
    kernel: 32
    # norm after each conv (none|batch|instance)
    norm: none
    # activation after each conv (relu|leaky_relu)
    activation: leaky_relu
    # negative slope of leaky_relu
    leaky_slope: 0.20000000000000001
  transformer:
    # post-norm encoder layers
    layers: 2
    # attention heads (must divide d)
    heads: 4
    # hidden width of the feed-forward block
    feedforward: 128
    # dropout on attention probabilities, sublayer outputs and feed-forward
    dropout: 0.5
    # feed-forward activation (relu|gelu)
    activation: relu
  attention:
    # band half-width in frames at full resolution
    delta: 50
    # additive score outside the band (the authors' -1e5)
    mask_value: -100000.0
    # true: |i-j| < delta (the paper); false: j-i in [-delta, delta-1] (the code)
    band_symmetric: false
  # false: a per-frame Linear replaces the convs (the authors' isTrans alone)
  use_convs: true
  # false: the convs alone (the authors' isConv alone)
  use_transformer: true
