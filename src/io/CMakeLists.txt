# Errors, .npy files, atomic output files, progress reporting, YAML configs, tool scaffolding,
# base64, gzip (the encodings of a `view` page's data) and PNG.
target_sources(dancepro PRIVATE
  error.cpp
  npy.cpp
  atomic_file.cpp
  progress.cpp
  config.cpp
  tool.cpp
  base64.cpp
  png.cpp
  utf8.cpp
  gzip.cpp
)
