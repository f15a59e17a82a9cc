# Sources of the data module (headers in include/dancepro/data/).
target_sources(dancepro_torch PRIVATE
  alignment.cpp
  amateur_recipe.cpp
  augment_output.cpp
  batch.cpp
  cache.cpp
  dance_set.cpp
  music_features.cpp
  network_inputs.cpp
  octahedral.cpp
  training_set.cpp
)
