# Enhancement stage (DESIGN §5.4, §5.6). The model section is dump_config of nn::enhance_net_schema:
# the authors' network at its defaults. Data and optimiser sections come with the training tools.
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
