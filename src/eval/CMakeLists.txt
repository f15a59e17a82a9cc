# Sources of the eval module (headers in include/dancepro/eval/): the metrics of DESIGN §6.
dancepro_layer(eval DEPENDS io motion audio align augment)
target_sources(dancepro_eval PRIVATE
  summary.cpp
  time_error.cpp
  pose_error.cpp
  kinetic_features.cpp
  frechet_distance.cpp
  smpl_joint_map.cpp
  geometric_features.cpp
  beat_align.cpp
  amateur_manifest.cpp
  position_set.cpp
  set_metrics.cpp
  set_report.cpp
)
target_link_libraries(dancepro_eval PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
