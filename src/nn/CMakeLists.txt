# Sources of the nn module (headers in include/dancepro/nn/).
dancepro_layer(nn DEPENDS io motion)
target_sources(dancepro_nn PRIVATE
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
target_link_libraries(dancepro_nn PUBLIC dancepro_torch_deps PRIVATE nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
dancepro_torch_header(dancepro_nn)
