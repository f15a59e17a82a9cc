# Tests of the data module, one file per source file of src/data/, plus two helpers: made-up
# dances (synthetic_dances) and the shared amateur_val set read once (amateur_val_set).
dancepro_test_suite(data TORCH USES eval SOURCES
  ablation_alignment_test.cpp
  alignment_test.cpp
  amateur_recipe_test.cpp
  amateur_val_set.cpp
  augment_output_test.cpp
  batch_layout_test.cpp
  batch_test.cpp
  cache_test.cpp
  dance_set_test.cpp
  network_inputs_test.cpp
  song_features_test.cpp
  octahedral_test.cpp
  synthetic_dances.cpp
  training_set_test.cpp
)
