# Sources of the data module (headers in include/dancepro/data/).
dancepro_layer(data DEPENDS io motion audio align augment nn)
target_sources(dancepro_data PRIVATE
  alignment.cpp
  amateur_recipe.cpp
  amateur_resynthesis.cpp
  augment_output.cpp
  batch.cpp
  cache.cpp
  cache_tensors.cpp
  dance_set.cpp
  song_features.cpp
  network_inputs.cpp
  octahedral.cpp
  training_set.cpp
)
target_link_libraries(dancepro_data PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
dancepro_torch_header(dancepro_data)
