# Sources of the augment module (headers in include/dancepro/augment/): key-pose augmentation,
# DESIGN §5.3, one step per file, and the batch job behind the `augment` tool.
dancepro_layer(augment DEPENDS io motion)
target_sources(dancepro_augment PRIVATE
  config.cpp
  random_stream.cpp
  motion_beats.cpp
  key_frames.cpp
  spatial_disturbance.cpp
  temporal_disturbance.cpp
  ground_truth.cpp
  augment_dance.cpp
  dance_inputs.cpp
  manifest.cpp
  manifest_reader.cpp
  augment_job.cpp
)
target_link_libraries(dancepro_augment PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
