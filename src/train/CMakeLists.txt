# Sources of the train module (headers in include/dancepro/train/).
dancepro_layer(train DEPENDS io motion align eval nn data)
target_sources(dancepro_train PRIVATE
  align_training.cpp
  alignment_paths.cpp
  autocast.cpp
  batch_shard.cpp
  checkpoint.cpp
  dance_inference.cpp
  distributed.cpp
  enhance_training.cpp
  epoch_loop.cpp
  finetune_cells.cpp
  gradient_reducer.cpp
  layout_losses.cpp
  metrics_log.cpp
  model_export.cpp
  process_launcher.cpp
  run_directory.cpp
  run_setup.cpp
  training_config.cpp
  validation.cpp
)
target_link_libraries(dancepro_train PRIVATE nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
dancepro_torch_header(dancepro_train)
# Without the backends (a LibTorch whose c10d headers do not build here) data-parallel runs
# are refused with a clear error; one process trains as ever.
if(NOT DANCEPRO_WITH_C10D_BACKENDS)
  set_source_files_properties(distributed.cpp PROPERTIES COMPILE_DEFINITIONS DANCEPRO_NO_C10D_BACKENDS=1)
endif()
