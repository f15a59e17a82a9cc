# Sources of the pipeline module (headers in include/dancepro/pipeline/): `enhance` end to end.
target_sources(dancepro_torch PRIVATE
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
set_source_files_properties(models.cpp TARGET_DIRECTORY dancepro_torch PROPERTIES
  COMPILE_DEFINITIONS DANCEPRO_MODEL_DIR="${PROJECT_SOURCE_DIR}/data/models")
