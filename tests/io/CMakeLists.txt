# Tests of the io module, one file per source file of src/io/.
dancepro_test_suite(io SOURCES
  npy_test.cpp
  atomic_file_test.cpp
  config_test.cpp
  error_test.cpp
  hashing_test.cpp
  png_test.cpp
  utf8_test.cpp
  base64_test.cpp
  gzip_test.cpp
  parallel_for_test.cpp
  choices_test.cpp
)
