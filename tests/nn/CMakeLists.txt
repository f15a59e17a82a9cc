# Tests of the nn module, one file per source file of src/nn/ (authors_reference.hpp holds the
# authors' dense constructions that the windowed ones are tested against).
dancepro_test_suite(nn TORCH SOURCES
  network_config_test.cpp
  ablation_variants_test.cpp
  band_mask_test.cpp
  band_attention_test.cpp
  weight_init_test.cpp
  transformer_test.cpp
  encoder_test.cpp
  align_net_test.cpp
  affinity_test.cpp
  enhance_net_test.cpp
  direction_fk_test.cpp
  losses_test.cpp
  safetensors_test.cpp
  model_file_test.cpp
  network_file_test.cpp
)
if(TARGET test_nn)
  target_link_libraries(test_nn PRIVATE yaml-cpp::yaml-cpp)
endif()
