# Errors, .npy files, atomic output files, progress reporting, YAML configs, tool scaffolding.
target_sources(dancepro PRIVATE
  error.cpp
  npy.cpp
  atomic_file.cpp
  progress.cpp
  config.cpp
  tool.cpp
  utf8.cpp
)
