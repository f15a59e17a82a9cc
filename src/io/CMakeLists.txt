# Errors, .npy files, atomic output files, progress reporting, YAML configs, tool scaffolding,
# base64, gzip (the encodings of a `view` page's data) and PNG.
dancepro_layer(io)
target_sources(dancepro_io PRIVATE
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
target_link_libraries(dancepro_io
  PUBLIC Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp CLI11::CLI11 ZLIB::ZLIB)
