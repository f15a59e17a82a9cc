# Sources of the data module (headers in include/dancepro/data/).
target_sources(dancepro_torch PRIVATE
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
