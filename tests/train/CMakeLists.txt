# Tests of the train module, one file per source file of src/train/, plus tiny_runs (made-up
# dances and networks small enough to overfit in a second) and the data tests' helpers.
dancepro_test_suite(train TORCH SOURCES
  ablation_training_test.cpp
  align_training_test.cpp
  alignment_paths_test.cpp
  autocast_test.cpp
  batch_prefetcher_test.cpp
  batch_shard_test.cpp
  checkpoint_test.cpp
  dance_inference_test.cpp
  distributed_training_test.cpp
  enhance_training_test.cpp
  epoch_loop_test.cpp
  finetune_cells_test.cpp
  gradient_reducer_test.cpp
  layout_losses_test.cpp
  metrics_log_test.cpp
  model_export_test.cpp
  run_directory_test.cpp
  run_setup_test.cpp
  shipped_models_test.cpp
  training_config_test.cpp
  training_tools_test.cpp
  validation_test.cpp
  tiny_runs.cpp
  ../data/amateur_val_set.cpp
  ../data/synthetic_dances.cpp
)
if(TARGET test_train)
  add_dependencies(test_train train-align train-enhance)  # training_tools_test.cpp runs them
endif()
