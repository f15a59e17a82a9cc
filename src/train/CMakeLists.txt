# Sources of the train module (headers in include/dancepro/train/).
target_sources(dancepro_torch PRIVATE
  align_training.cpp
  alignment_paths.cpp
  autocast.cpp
  batch_prefetcher.cpp
  checkpoint.cpp
  dance_inference.cpp
  enhance_training.cpp
  epoch_loop.cpp
  finetune_cells.cpp
  layout_losses.cpp
  metrics_log.cpp
  model_export.cpp
  run_directory.cpp
  run_setup.cpp
  training_config.cpp
  validation.cpp
)
