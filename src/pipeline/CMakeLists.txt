# Sources of the pipeline module (headers in include/dancepro/pipeline/): `enhance` end to end.
dancepro_layer(pipeline DEPENDS io motion audio align eval nn data train)
target_sources(dancepro_pipeline PRIVATE
  affinity_plot.cpp
  beat_timing.cpp
  canonical_track.cpp
  enhance.cpp
  enhance_jobs.cpp
  enhance_outputs.cpp
  enhance_report.cpp
  enhance_set.cpp
  feedback.cpp
  feedback_json.cpp
  feedback_plot.cpp
  feedback_set.cpp
  limb_amplitude.cpp
  models.cpp
)
# The shipped models live in the source tree (data/models/, models.hpp).
set_source_files_properties(models.cpp PROPERTIES
  COMPILE_DEFINITIONS DANCEPRO_MODEL_DIR="${PROJECT_SOURCE_DIR}/data/models")
target_link_libraries(dancepro_pipeline PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
dancepro_torch_header(dancepro_pipeline)
