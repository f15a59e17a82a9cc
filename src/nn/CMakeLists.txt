# Sources of the nn module (headers in include/dancepro/nn/).
target_sources(dancepro_torch PRIVATE
  device.cpp
  network_config.cpp
  band_mask.cpp
  band_attention.cpp
  weight_init.cpp
  transformer.cpp
  encoder.cpp
  align_net.cpp
  affinity.cpp
  enhance_net.cpp
  direction_fk.cpp
  losses.cpp
  safetensors.cpp
  model_file.cpp
  network_file.cpp
)
