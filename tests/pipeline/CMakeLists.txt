# Tests of the pipeline module (`enhance` end to end), one file per source file of src/pipeline/,
# plus the tools that run it.
dancepro_test_suite(pipeline TORCH SOURCES
  affinity_plot_test.cpp
  beat_timing_test.cpp
  canonical_track_test.cpp
  enhance_test.cpp
  enhance_files_test.cpp
  enhance_jobs_test.cpp
  enhance_report_test.cpp
  models_test.cpp
  enhance_tool_test.cpp
  agreement_test.cpp
  feedback_test.cpp
  feedback_json_test.cpp
  feedback_plot_test.cpp
  feedback_set_test.cpp
  feedback_tool_test.cpp
  limb_amplitude_test.cpp
  pipeline_fixtures.cpp
  feedback_dances.cpp
)
add_dependencies(test_pipeline enhance eval)  # the tool tests run them
